#The core 's hardware interfaces over the hardware topics (the controller' s side).
kg_add_library(NAME ros_hardware SOURCES wait.cc hardware_link.cc PUBLIC_DEPS kg::ros_conversions
                   kg::arm kg::pipeline kg::hardware kg::geometry PRIVATE_DEPS kg::common)
