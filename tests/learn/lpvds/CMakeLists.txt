kg_add_test(lyapunov_learner_test.cc DEPS kg::lpvds)
kg_add_test(lpvds_learner_test.cc DEPS kg::lpvds kg::testing)
