#!/bin/sh
# Installs the Debian 12 (bookworm) packages needed to configure, build and test isph2,
# and nothing else (`--no-install-recommends`). Idempotent: it does nothing when every
# package is already installed, and runs `apt-get update` only when the package lists are
# missing or older than a day. Run as root (or through sudo).
#
# Why the less obvious packages are here:
#   catch2                 Catch2 v2 (catch2/catch.hpp), the test framework of tests/core
#                          and tests/vtk.
#   libsuitesparse-dev     UMFPACK and CHOLMOD: pressure-solver back-ends, and CHOLMOD factorises
#                          the compatible kernel's constraints (src/operators/compatible_kernel).
#   libspectra-dev         Spectra (header-only Arnoldi on top of Eigen): the leading
#                          eigenvalues of the projection's velocity map in `isph2 analyse`.
#   libhypre-dev           hypre's BoomerAMG (algebraic multigrid) with its GMRES and
#                          BiCGSTAB: the solver.type gmres_amg / bicgstab_amg pressure
#                          solvers, whose iterations do not grow with the particle count.
#                          Debian builds it with OpenMPI (already here for HDF5); optional
#                          at build time (cmake -DISPH2_WITH_HYPRE=OFF).
#   libtomlplusplus-dev    case files (TOML); libcli11-dev: the `isph2` command line.
#   libhdf5-openmpi-dev    HDF5 output. The MPI build, not libhdf5-dev: ParaView links
#                          libhdf5_openmpi, and a plugin linking the serial HDF5 would load
#                          two HDF5 libraries into pvpython (docs: docs/environment.md).
#   paraview-dev           ParaView 5.11's CMake config, headers and its bundled VTK 9.2
#                          (libvtk*-pv5.11). Our filters must build against this VTK: classes
#                          built against Debian's VTK 9.1 (libvtk9-dev) cannot be loaded into
#                          pvpython, and python3-vtk9 conflicts with python3-paraview.
#   python3-paraview       pvpython/pvbatch's `paraview` and `vtkmodules` packages, also
#                          usable from /usr/bin/python3.
#   python3-dev            Python.h, for the Python wrapping of our VTK module
#                          (VTK's config requires Python3 Development.Module).
#   libopenmpi-dev         MPI's C bindings: ParaView's VTK::mpi target links MPI::MPI_C,
#                          so its config fails to generate without them, even for our
#                          serial code (libhdf5-openmpi-dev also pulls it in).
#   python3-matplotlib     pvpython/plot_observables.py (observables against reference data).
#   python3-h5py           bench/standing_wave.py reads the runs' particles.h5 frames.
#   xvfb, xauth            ParaView's VTK here renders through X only; pvbatch aborts with
#                          no DISPLAY, so the launchers run it under `xvfb-run` (which needs
#                          xauth).
#   libgl1-mesa-dri        Mesa's software rasteriser (llvmpipe) that renders under Xvfb.
#                          (Also pulled in through libglx-mesa0; named here because the
#                          rendering tests depend on it.)
#   libosmesa6-dev         Mesa's OSMesa (GL/osmesa.h, libOSMesa): ISPH2::Rendering renders
#                          through it with no X server at all, and the launchers preload it
#                          into pvbatch/pvpython (vtkfilters/Rendering, docs/environment.md).
#   libglew-dev            not used by our code, but VTK::RenderingOpenGL2's CMake target
#                          links GLEW::GLEW, which the config only creates when GLEW's
#                          headers and library are found; ISPH2::Rendering needs that module.
#   ffmpeg                 encodes the comparison animation (pvpython/compare.py) from its
#                          PNG frames into MP4 (libx264) and GIF.
#
# Not needed, although ParaView's full CMake config asks for them: the Qt5 -dev packages,
# liblz4-dev, libdouble-conversion-dev, libtiff-dev, libgl2ps-dev,
# libprotobuf-dev, libfmt-dev, libutfcpp-dev, the FFmpeg -dev packages, libnetcdf-dev,
# libgdal-dev, ... vtkfilters/CMakeLists.txt asks for components only (ParaView:
# RemotingCore; VTK: CommonCore CommonDataModel CommonExecutionModel Python
# WrappingPythonCore), and ParaView's config then only looks for the third-party packages of
# those modules: Python3 and MPI (required), Eigen3 (the core needs it anyway), and EXPAT,
# LZ4, LZMA, ZLIB, double-conversion, utf8cpp and FFMPEG, which may all be missing. Checked
# by configuring, building and running every VTK and Python test with each of those seven
# disabled (cmake -DCMAKE_DISABLE_FIND_PACKAGE_<name>=ON); disabling MPI breaks the config.
set -eu

PACKAGES="
  g++ cmake ninja-build
  libeigen3-dev libspectra-dev catch2 libsuitesparse-dev libtomlplusplus-dev libcli11-dev
  libhypre-dev
  libhdf5-openmpi-dev
  paraview-dev python3-paraview python3-dev libopenmpi-dev
  xvfb xauth libgl1-mesa-dri
  libosmesa6-dev libglew-dev ffmpeg
  python3-matplotlib python3-h5py
"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
if [ -z "$missing" ]; then
  echo "install-deps: all packages are installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing:$missing; run as root (sudo $0)" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
# Refresh the lists only if they are absent or stale (older than a day).
if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*_Packages*' -mtime -1 2>/dev/null)" ]; then
  apt-get update
fi
echo "install-deps: installing$missing"
# shellcheck disable=SC2086 # word splitting of the package list is intended
apt-get install -y --no-install-recommends $missing
