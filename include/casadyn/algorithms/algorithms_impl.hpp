// All algorithm definitions, for instantiating them on a scalar other than double
// (the symbolic layer does so for casadi::SX).
#pragma once

#include "casadyn/algorithms/aba.hxx"
#include "casadyn/algorithms/centroidal.hxx"
#include "casadyn/algorithms/configuration.hxx"
#include "casadyn/algorithms/contact.hxx"
#include "casadyn/algorithms/coriolis_matrix.hxx"
#include "casadyn/algorithms/crba.hxx"
#include "casadyn/algorithms/data.hxx"
#include "casadyn/algorithms/energy.hxx"
#include "casadyn/algorithms/frame_kinematics.hxx"
#include "casadyn/algorithms/kinematics.hxx"
#include "casadyn/algorithms/regressor.hxx"
#include "casadyn/algorithms/rnea.hxx"
#include "casadyn/algorithms/rnea_derivatives.hxx"
