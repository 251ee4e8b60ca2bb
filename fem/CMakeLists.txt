trackdyn_folder_library(fem fem)
target_link_libraries(trackdyn_fem PUBLIC Eigen3::Eigen)
