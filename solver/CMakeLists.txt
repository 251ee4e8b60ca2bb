trackdyn_folder_library(solver solver)
target_link_libraries(trackdyn_solver PUBLIC trackdyn::fem trackdyn::vehicle trackdyn::geometry
                                      OpenMP::OpenMP_CXX PRIVATE trackdyn_sundials)
