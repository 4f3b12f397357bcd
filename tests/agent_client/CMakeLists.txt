gaitswarm_test(gaitswarm_agent_client_tests
  SOURCES nao_backend_test.cpp
  DEPS gaitswarm::agent_client)
