#LPV - DS learning(Figueroa& Billard 2018, after ds - opt) : a Lyapunov matrix P
#estimated from the demonstrations, a direction - aware GMM over positions and
#velocity directions, and the stable A_k of SEDS's parametrisation under
#A_k ^ T P + P A_k < 0.
kg_add_library(NAME lpvds SOURCES lyapunov_learner.cc lpvds_learner.cc PUBLIC_DEPS
                   kg::seds kg::demos_io kg::dynamics Eigen3::Eigen PRIVATE_DEPS
                       kg::gmm kg::common NLopt::nlopt)
