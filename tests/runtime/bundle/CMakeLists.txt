kg_add_test(bundle_test.cc DEPS kg::bundle)
