kg_add_test(grasp_database_test.cc DEPS kg::graspdb kg::models)
