"""The plugin XML's default values equal the C++ defaults (which come from the core).

For every Int/DoubleVectorProperty with command SetX of every proxy, compares
default_values with a fresh C++ object's GetX(); for enumerations, also checks that each
entry's text is what GetXAsString() says for its value.
"""
import sys
import xml.etree.ElementTree as ET

import isph2


def check_proxy(proxy):
    cls = proxy.get("class")
    failures, checked = [], 0
    for prop in proxy:
        if prop.tag not in ("IntVectorProperty", "DoubleVectorProperty"):
            continue
        command = prop.get("command", "")
        if not command.startswith("Set") or prop.get("number_of_elements") != "1":
            continue
        name = command[3:]
        xml_value = float(prop.get("default_values"))
        cpp_value = getattr(getattr(isph2, cls)(), "Get" + name)()
        checked += 1
        if abs(xml_value - cpp_value) > 1e-12 * max(1.0, abs(cpp_value)):
            failures.append("%s.%s: XML %r, C++ %r" % (cls, name, xml_value, cpp_value))
        for entry in prop.iter("Entry"):
            obj = getattr(isph2, cls)()
            getattr(obj, command)(int(entry.get("value")))
            text = getattr(obj, "Get%sAsString" % name)()
            if text != entry.get("text"):
                failures.append("%s.%s = %s: XML says %r, C++ says %r"
                                % (cls, name, entry.get("value"), entry.get("text"), text))
    return failures, checked


def main():
    root = ET.parse(isph2.plugin_xml_path()).getroot()
    failures, checked = [], 0
    for proxy in root.iter("SourceProxy"):
        f, c = check_proxy(proxy)
        failures += f
        checked += c
    for f in failures:
        print("MISMATCH " + f)
    print("checked %d defaults, %d mismatches" % (checked, len(failures)))
    return 1 if failures or checked < 14 else 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
