gaitswarm_library(common
  SOURCES config.cpp log.cpp run_files.cpp
  DEPS Eigen3::Eigen spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
