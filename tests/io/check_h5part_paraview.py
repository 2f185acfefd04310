"""Checks that ParaView's own H5PartReader reads an isph2 H5Part file as intended.

Run with pvpython (no isph2 plugin needed):  pvpython check_h5part_paraview.py FILE.h5part
FILE is written by isph2_io_write_sample (write_h5part_sample.cpp); the expected values below
are the formulas of that program, in particle index i and step s. Exits 1 on any mismatch.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import Delete, H5PartReader
from vtkmodules.vtkCommonDataModel import vtkDataObject

N_PARTICLES = 7
TIMES = [0.0, 0.125, 0.25]
# Data-contract arrays and their component counts as ParaView should show them: 2-vectors
# become 3-component arrays (velocity_0/_1/_2 combined by the reader), scalars stay scalars.
EXPECTED_ARRAYS = {
    "velocity": 3, "surface_normal": 3, "pressure": 1, "density": 1, "volume": 1,
    "mass": 1, "kind": 1, "free_surface": 1, "det_L": 1, "lambda_min": 1,
}
EXPECTED_TYPES = {"kind": "int", "free_surface": "unsigned char", "pressure": "double"}

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)
    return condition


def check_arrays(point_data, s):
    for name, ncomp in EXPECTED_ARRAYS.items():
        array = point_data.GetArray(name)
        if not expect(array is not None, f"step {s}: no point array '{name}'"):
            continue
        expect(array.GetNumberOfComponents() == ncomp,
               f"step {s}: '{name}' has {array.GetNumberOfComponents()} components, "
               f"expected {ncomp}")
        expect(array.GetNumberOfTuples() == N_PARTICLES,
               f"step {s}: '{name}' has {array.GetNumberOfTuples()} tuples")
        if name in EXPECTED_TYPES:
            expect(array.GetDataTypeAsString() == EXPECTED_TYPES[name],
                   f"step {s}: '{name}' is {array.GetDataTypeAsString()}, "
                   f"expected {EXPECTED_TYPES[name]}")
    for leftover in ("velocity_0", "velocity_1", "surface_normal_0"):
        expect(point_data.GetArray(leftover) is None,
               f"step {s}: component array '{leftover}' was not combined into a vector")


def check_values(data, s):
    pd = data.GetPointData()
    pressure, velocity, kind = pd.GetArray("pressure"), pd.GetArray("velocity"), pd.GetArray("kind")
    if pressure is None or velocity is None or kind is None:
        return  # already reported by check_arrays
    for i in range(min(N_PARTICLES, data.GetNumberOfPoints())):
        expect(pressure.GetValue(i) == 1000.0 * s + i,
               f"step {s}: pressure[{i}] = {pressure.GetValue(i)}, expected {1000.0 * s + i}")
        expect(velocity.GetTuple3(i) == (i + 0.5, -float(s), 0.0),
               f"step {s}: velocity[{i}] = {velocity.GetTuple3(i)}")
        expect(kind.GetValue(i) == i % 4, f"step {s}: kind[{i}] = {kind.GetValue(i)}")
        point = data.GetPoint(i)
        want = (0.1 * i + s, -0.2 * i, 0.0)
        expect(all(abs(a - b) <= 1e-12 for a, b in zip(point, want)),
               f"step {s}: point {i} = {point}, expected {want}")


def main(path):
    if not expect(os.path.isfile(path), f"no file '{path}'"):
        return
    reader = H5PartReader(FileName=path)
    times = list(reader.TimestepValues)
    if not expect(times == TIMES, f"time steps {times}, expected {TIMES}") and not times:
        return  # the reader found nothing; every further check would fail the same way
    for s, t in enumerate(TIMES):
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        expect(data.IsA("vtkPolyData"), f"step {s}: output is {data.GetClassName()}")
        expect(data.GetNumberOfPoints() == N_PARTICLES,
               f"step {s}: {data.GetNumberOfPoints()} points, expected {N_PARTICLES}")
        expect(data.GetNumberOfVerts() == N_PARTICLES,
               f"step {s}: {data.GetNumberOfVerts()} vertex cells, expected {N_PARTICLES}")
        info = data.GetInformation()
        if info.Has(vtkDataObject.DATA_TIME_STEP()):
            expect(info.Get(vtkDataObject.DATA_TIME_STEP()) == t,
                   f"step {s}: data time {info.Get(vtkDataObject.DATA_TIME_STEP())}, expected {t}")
        check_arrays(data.GetPointData(), s)
        check_values(data, s)
    # Delete the reader before exit: HDF5's atexit handler otherwise closes the reader's file
    # first, and H5Part then prints harmless "H5Gclose(): not a group" errors.
    Delete(reader)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    try:
        main(sys.argv[1])
    except Exception as error:  # any failure of ParaView itself is a failed test too
        failures.append(f"{type(error).__name__}: {error}")
    for failure in failures:
        print("FAIL:", failure)
    print("OK" if not failures else f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)
