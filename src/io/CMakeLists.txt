# isph2_io: HDF5 (H5Part) time series and checkpoints, CSV time series.
# Its own library so the numerical core does not need HDF5.

# ParaView 5.11 links libhdf5_openmpi.so; linking the same HDF5 keeps a single HDF5 library in
# pvpython/pvbatch once the VTK layer links this library (two HDF5s in one process share
# symbol names and break each other). pkg-config names that build exactly; FindHDF5 with
# HDF5_PREFER_PARALLEL is the fallback for machines without the .pc file.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ISPH2_HDF5 QUIET IMPORTED_TARGET GLOBAL hdf5-openmpi)
endif()
if(ISPH2_HDF5_FOUND)
  set(isph2_hdf5_target PkgConfig::ISPH2_HDF5)
  message(STATUS "isph2_io: HDF5 ${ISPH2_HDF5_VERSION} from pkg-config hdf5-openmpi "
                 "(${ISPH2_HDF5_LINK_LIBRARIES})")
else()
  set(HDF5_PREFER_PARALLEL ON)
  find_package(HDF5 REQUIRED COMPONENTS C)
  if(NOT HDF5_IS_PARALLEL)
    message(WARNING "isph2_io: linking serial HDF5 (${HDF5_C_LIBRARIES}); ParaView links the "
                    "openmpi build, so pvpython would load two HDF5 libraries")
  endif()
  if(TARGET HDF5::HDF5)
    set_target_properties(HDF5::HDF5 PROPERTIES IMPORTED_GLOBAL TRUE)
    set(isph2_hdf5_target HDF5::HDF5)
  else()
    add_library(isph2_hdf5_found INTERFACE)
    target_include_directories(isph2_hdf5_found INTERFACE ${HDF5_C_INCLUDE_DIRS})
    target_link_libraries(isph2_hdf5_found INTERFACE ${HDF5_C_LIBRARIES})
    target_compile_definitions(isph2_hdf5_found INTERFACE ${HDF5_C_DEFINITIONS})
    set(isph2_hdf5_target isph2_hdf5_found)
  endif()
  message(STATUS "isph2_io: HDF5 ${HDF5_VERSION} from FindHDF5 (${HDF5_C_LIBRARIES})")
endif()

# One name for the chosen HDF5, for the io tests that inspect files with the C API.
add_library(isph2_hdf5 INTERFACE)
add_library(ISPH2::hdf5 ALIAS isph2_hdf5)
target_link_libraries(isph2_hdf5 INTERFACE ${isph2_hdf5_target})

add_library(isph2_io STATIC
  h5_util.cpp
  h5part_writer.cpp
  h5part_reader.cpp
  csv_writer.cpp
  csv_reader.cpp
  checkpoint.cpp
  output_continuation.cpp
)
add_library(ISPH2::io ALIAS isph2_io)
# Headers are included as "io/...", from the src/ directory that isph2_core already exports.
target_link_libraries(isph2_io PUBLIC isph2_core PRIVATE isph2_hdf5)
isph2_set_warnings(isph2_io)
