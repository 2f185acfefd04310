"""The plugin XML's default values equal the C++ defaults (which come from the core).

For every Int/DoubleVectorProperty with command SetX of every proxy, compares
default_values with a fresh C++ object's GetX() (element by element for vector properties);
for enumerations, also checks that each entry's text is what GetXAsString() says for its
value. Every proxy of the issue must be there.
"""
import sys
import xml.etree.ElementTree as ET

import isph2

REQUIRED_PROXIES = ("ISPH2Source", "ISPH2Step", "ISPH2FreeSurfaceDetector",
                    "ISPH2PressureVisualiser", "ISPH2Derivatives")


def check_proxy(proxy):
    cls = proxy.get("class")
    failures, checked = [], 0
    for prop in proxy:
        if prop.tag not in ("IntVectorProperty", "DoubleVectorProperty"):
            continue
        command = prop.get("command", "")
        if not command.startswith("Set") or prop.get("information_only") == "1":
            continue
        name = command[3:]
        xml_values = [float(v) for v in prop.get("default_values").split()]
        cpp_values = getattr(getattr(isph2, cls)(), "Get" + name)()
        if not isinstance(cpp_values, (tuple, list)):
            cpp_values = [cpp_values]
        checked += 1
        if len(xml_values) != len(cpp_values) or any(
                abs(x - c) > 1e-12 * max(1.0, abs(c)) for x, c in zip(xml_values, cpp_values)):
            failures.append("%s.%s: XML %r, C++ %r" % (cls, name, xml_values, cpp_values))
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
    names = {proxy.get("name") for proxy in root.iter("SourceProxy")}
    for required in REQUIRED_PROXIES:
        if required not in names:
            failures.append("proxy %s is missing" % required)
    for proxy in root.iter("SourceProxy"):
        f, c = check_proxy(proxy)
        failures += f
        checked += c
    for f in failures:
        print("MISMATCH " + f)
    print("checked %d defaults, %d mismatches" % (checked, len(failures)))
    return 1 if failures or checked < 35 else 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
