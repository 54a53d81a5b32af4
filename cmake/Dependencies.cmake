# All dependencies are Debian 12 packages (README, "Set-up").
find_package(Simbody REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(SUNDIALS REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(PkgConfig REQUIRED)
# zlib1g-dev: exoguard dataset pack writes and predictor ship reads the fall data's gzip parts.
find_package(ZLIB REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Debian's ipopt.pc lists its private dependencies in Libs, among them -ldmumps_seq, the
# sequential MUMPS with a stub MPI (MPI_Init & co. that do nothing). Linked directly, that stub
# precedes Open MPI in the executable's load order, so MPI_Init resolves to it and every mpirun
# aborts with "MPI_Comm_size() called before MPI_INIT". Link libipopt alone: its own DT_NEEDED
# entries bring MUMPS in behind Open MPI, where its private calls still bind within it.
find_library(IPOPT_LIBRARY ipopt HINTS ${IPOPT_LIBRARY_DIRS} REQUIRED)
if(NOT TARGET exoguard_ipopt)
  add_library(exoguard_ipopt INTERFACE)
  target_include_directories(exoguard_ipopt INTERFACE ${IPOPT_INCLUDE_DIRS})
  target_compile_options(exoguard_ipopt INTERFACE ${IPOPT_CFLAGS_OTHER})
  target_link_libraries(exoguard_ipopt INTERFACE ${IPOPT_LIBRARY})
  add_library(exoguard::ipopt ALIAS exoguard_ipopt)
endif()

# libsvm ships no CMake or pkg-config files.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
if(NOT TARGET exoguard_libsvm)
  add_library(exoguard_libsvm INTERFACE)
  target_include_directories(exoguard_libsvm INTERFACE ${LIBSVM_INCLUDE_DIR})
  target_link_libraries(exoguard_libsvm INTERFACE ${LIBSVM_LIBRARY})
  add_library(exoguard::libsvm ALIAS exoguard_libsvm)
endif()

find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found: reports will have no figures (apt-get install gnuplot-nox)")
endif()
