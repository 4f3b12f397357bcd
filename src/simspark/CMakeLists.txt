gaitswarm_library(simspark
  SOURCES status.cpp framing.cpp sexp.cpp perception.cpp perception_format.cpp command.cpp trainer.cpp channel.cpp connection.cpp server_check.cpp
  DEPS gaitswarm::common gaitswarm::nao Boost::system Eigen3::Eigen)
