kg_add_test(gmm_em_test.cc DEPS kg::gmm)
