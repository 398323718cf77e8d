#pragma once
// gravcomp::control: the control law another robot links (Eigen and the core only). See
// gravcomp/control/controller.hpp for the controller, and README "Link the control law".
#include "gravcomp/control/controller.hpp"
#include "gravcomp/control/raven_gains.hpp"
#include "gravcomp/control/run_metrics.hpp"
