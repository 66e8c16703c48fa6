#pragma once
// Transitional, for cli/cmd_graspdb_build.cc, which includes this header.
// WriteGraspSet is declared beside ReadGraspSet in
// runtime/grasp/grasp_set_io.h: delete this file once cli/ includes that.

#include "runtime/grasp/grasp_set_io.h"
