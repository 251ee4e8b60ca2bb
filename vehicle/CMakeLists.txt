trackdyn_folder_library(vehicle vehicle)
target_link_libraries(trackdyn_vehicle PUBLIC Eigen3::Eigen)
