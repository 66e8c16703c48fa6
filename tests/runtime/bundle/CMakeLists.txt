kg_add_test(bundle_seal_test.cc DEPS kg::bundle)
kg_add_test(bundle_test.cc DEPS kg::bundle)
