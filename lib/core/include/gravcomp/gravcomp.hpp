#pragma once
// The whole core of libgravcomp: Eigen and the standard library only.
#include "gravcomp/chain.hpp"
#include "gravcomp/chain_spec.hpp"
#include "gravcomp/compensation.hpp"
#include "gravcomp/dh.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/regressor.hpp"
#include "gravcomp/rotating_base.hpp"
#include "gravcomp/sensor.hpp"
#include "gravcomp/transmission.hpp"
#include "gravcomp/types.hpp"
#include "gravcomp/workspace.hpp"
