trackdyn_folder_library(geometry geometry)
target_link_libraries(trackdyn_geometry PUBLIC Eigen3::Eigen)
