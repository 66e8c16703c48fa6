# Every external package, found once. Folders link the imported targets they
# need; the runtime links neither NLopt nor Ceres (see ../shared/STYLE.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(assimp REQUIRED)
find_package(CGAL 5 REQUIRED)                # CGAL::CGAL     (mesh repair, offline only)
include(GoogleTest)

# HDF5 is linked statically when its static library is installed: the shared
# libhdf5 needs libcurl, OpenSSL, GnuTLS, Kerberos and LDAP (30 shared
# libraries, for remote file drivers no bundle uses), about 15 ms of loading
# at every start of kgrasp. The static library brings only the objects the
# bundle code calls, and its filters need only szip and zlib.
get_filename_component(_kg_hdf5_dir "${HDF5_C_LIBRARY_hdf5}" DIRECTORY)
find_library(KG_HDF5_STATIC_LIBRARY NAMES libhdf5.a HINTS "${_kg_hdf5_dir}" NO_DEFAULT_PATH)
find_library(KG_SZIP_LIBRARY NAMES sz)
find_package(ZLIB)
add_library(kg_hdf5 INTERFACE)
target_include_directories(kg_hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
if(KG_HDF5_STATIC_LIBRARY AND KG_SZIP_LIBRARY AND ZLIB_FOUND)
  target_link_libraries(kg_hdf5 INTERFACE ${KG_HDF5_STATIC_LIBRARY} ${KG_SZIP_LIBRARY} ZLIB::ZLIB
                                          Threads::Threads ${CMAKE_DL_LIBS} m)
else()
  target_link_libraries(kg_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
endif()
target_compile_definitions(kg_hdf5 INTERFACE ${HDF5_DEFINITIONS})

# libpng for depth images (runtime/cloud_io). Linked as the bare library:
# PNG::PNG would put zlib on the command line ahead of the static HDF5, which
# needs it after.
find_package(PNG REQUIRED)
add_library(kg_png INTERFACE)
target_include_directories(kg_png SYSTEM INTERFACE ${PNG_INCLUDE_DIRS})
target_link_libraries(kg_png INTERFACE ${PNG_LIBRARY})

find_package(NLopt REQUIRED CONFIG)          # NLopt::nlopt   (offline only)
find_package(Ceres REQUIRED)                 # Ceres::ceres   (offline only)
find_package(fcl REQUIRED CONFIG)            # fcl            (grasp database)
find_package(mujoco REQUIRED CONFIG)         # mujoco::mujoco (simulation)
find_package(embree 3 REQUIRED CONFIG)       # embree         (depth camera)
find_package(orocos_kdl REQUIRED CONFIG)     # orocos-kdl     (arm kinematics)
find_package(PCL 1.12 REQUIRED COMPONENTS common io search kdtree sample_consensus segmentation features registration)

# PCL as two targets. Link them only from the few translation units that
# include PCL headers (they compile slowly). kg_pcl holds the algorithms the
# runtime uses (segmentation, search, features); kg_pcl_io adds PCL's file io,
# which links VTK (29 shared libraries): the runtime does not link it.
add_library(kg_pcl INTERFACE)
target_include_directories(kg_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(kg_pcl INTERFACE pcl_common FLANN::FLANN)
target_compile_definitions(kg_pcl INTERFACE ${PCL_DEFINITIONS})
add_library(kg_pcl_io INTERFACE)
target_link_libraries(kg_pcl_io INTERFACE kg_pcl pcl_io pcl_search pcl_kdtree pcl_sample_consensus pcl_segmentation
                                          pcl_features pcl_registration)

# OpenCV's surface_matching (PPF baseline in `kgrasp bench ppf`). Debian's
# libopencv-contrib-dev ships no CMake config: find the libraries directly.
find_path(OPENCV_INCLUDE_DIR opencv2/surface_matching.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIB opencv_core REQUIRED)
find_library(OPENCV_SURFACE_MATCHING_LIB opencv_surface_matching REQUIRED)
find_library(OPENCV_FLANN_LIB opencv_flann REQUIRED)
add_library(kg_opencv_ppf INTERFACE)
target_include_directories(kg_opencv_ppf SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(kg_opencv_ppf INTERFACE ${OPENCV_SURFACE_MATCHING_LIB} ${OPENCV_FLANN_LIB} ${OPENCV_CORE_LIB})
