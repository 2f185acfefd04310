"""Every row of the case-loader's bad-input table (tests/cases/bad_inputs.txt) through the
Python module: isph2.vtkISPH2Source with the row's text as its case file must report one VTK
error naming the file and containing the row's parts, leave an empty output, raise nothing
and not crash; and the same source then still loads a good case.

    test_bad_case_inputs.py TABLE GOOD_CASE SCRATCH_DIR
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bad_input_table  # noqa: E402
import isph2  # noqa: E402
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402


def write_row(row, scratch):
    path = os.path.join(scratch, row["name"] if row["file_row"] else "bad_case.toml")
    if os.path.isdir(path):
        shutil.rmtree(path)
    elif os.path.exists(path):
        os.remove(path)
    if row["directory"]:
        os.makedirs(path)
    elif not row["missing"]:
        with open(path, "wb") as f:
            f.write(row["text"])
    return path


def check_row(source, row, path, good_case):
    """The failures of one row, as strings (none: it passed)."""
    source.SetCaseFile(good_case)
    source.ClearSettings()
    source.AddSetting("resolution.dx=0.05")
    source.Update()
    if source.GetOutput().GetNumberOfPoints() == 0:
        return ["the good case gave no points"]
    errors = []
    source.ClearSettings()

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        errors.append(message)

    source.SetCaseFile(path)
    for s in row["sets"]:
        source.AddSetting(s)
    tag = source.AddObserver("ErrorEvent", on_error)
    source.Update()
    source.RemoveObserver(tag)
    if len(errors) != 1:
        return ["%d errors: %r" % (len(errors), errors)]
    missing = [p for p in [path] + bad_input_table.expected_from_file(row) if p not in errors[0]]
    failures = ["message lacks %r: %s" % (p, errors[0]) for p in missing]
    if source.GetOutput().GetNumberOfPoints() != 0 or source.GetNumberOfParticles() != 0:
        failures.append("output not empty: %d points" % source.GetOutput().GetNumberOfPoints())
    return failures


def main():
    table, good_case, scratch = sys.argv[1:4]
    os.makedirs(scratch, exist_ok=True)
    rows = bad_input_table.read(table)
    assert len(rows) >= 80, len(rows)
    source = isph2.vtkISPH2Source()  # ParticleSpacing 0: the case's dx, as the rows need
    failed = 0
    for row in rows:
        failures = check_row(source, row, write_row(row, scratch), good_case)
        for f in failures:
            print("FAIL %s:%d %s: %s" % (table, row["line"], row["what"], f))
        failed += bool(failures)
    print("%d of %d bad-input rows as VTK errors through import isph2 (%s)" %
          (len(rows) - failed, len(rows), sys.executable))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
