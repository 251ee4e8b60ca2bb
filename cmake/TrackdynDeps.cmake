# Third-party dependencies, all from Debian 12 packages (scripts/install-deps.sh installs them).
# A fuzzing build (fuzz/) finds the little it needs itself: no SUNDIALS, no OpenMP.
if(TRACKDYN_BUILD_FUZZ)
  return()
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3.10 REQUIRED)

# SUNDIALS: Debian's SUNDIALSConfig.cmake drags in PETSc/hypre/MPI targets, so the few libraries
# trackdyn uses are found directly.
find_path(SUNDIALS_INCLUDE_DIR ida/ida.h REQUIRED)
foreach(_lib ida sunlinsolklu sunmatrixsparse nvecserial)
  find_library(SUNDIALS_${_lib}_LIBRARY NAMES sundials_${_lib} REQUIRED)
endforeach()
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(_lib klu amd colamd btf suitesparseconfig)
  find_library(SS_${_lib}_LIBRARY NAMES ${_lib} REQUIRED)
endforeach()
add_library(trackdyn_sundials INTERFACE)
target_include_directories(trackdyn_sundials SYSTEM INTERFACE ${SUNDIALS_INCLUDE_DIR} ${KLU_INCLUDE_DIR})
target_link_libraries(trackdyn_sundials INTERFACE
  ${SUNDIALS_ida_LIBRARY} ${SUNDIALS_sunlinsolklu_LIBRARY} ${SUNDIALS_sunmatrixsparse_LIBRARY}
  ${SUNDIALS_nvecserial_LIBRARY} ${SS_klu_LIBRARY} ${SS_amd_LIBRARY} ${SS_colamd_LIBRARY}
  ${SS_btf_LIBRARY} ${SS_suitesparseconfig_LIBRARY} m)

find_package(benchmark QUIET)
