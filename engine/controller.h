// The hexapod's closed-loop controller: a multi-layer perceptron 24 -> 8 -> 12 with biases.
//
// Genome layout (308 values, all within [kGenomeLower, kGenomeUpper]):
//   [0, 192)    hidden weights W1, row-major (8 x 24): W1[h][i] = g[h * 24 + i]
//   [192, 200)  hidden biases b1 (8)
//   [200, 296)  output weights W2, row-major (12 x 8): W2[o][h] = g[200 + o * 8 + h]
//   [296, 308)  output biases b2 (12)
// Inputs (24): the controller's 12 angles in leg order (alpha_0, beta_0, ..., alpha_5, beta_5):
// the hip's and knee's joint positions times their signs (hexapod.h joint_sign), each divided by
// its half range (pi/2, so within [-1, 1]); then their 12 velocities in the same order and signs,
// divided by their servo's velocity limit (5 rad/s, the actuators' ctrlrange) and clipped to
// [-1, 1].
// Activations: tanh on the hidden and on the output layer.
// Outputs (12): target angles in the same order, y in (-1, 1) mapped linearly onto the angle's
// range; the joints' targets are hip sign * alpha, knee sign * beta, ankle sign * beta.
#pragma once

#include <array>
#include <span>
#include <string>

#include "engine/evaluation.h"

namespace ruda {

inline constexpr int kControllerInputs = 24;
inline constexpr int kControllerHidden = 8;
inline constexpr int kControllerOutputs = 12;
inline constexpr int kGenomeSize = (kControllerInputs + 1) * kControllerHidden +
                                   (kControllerHidden + 1) * kControllerOutputs;  // 308
inline constexpr double kGenomeLower = -1.0;
inline constexpr double kGenomeUpper = 1.0;

using ControllerInputs = std::array<double, kControllerInputs>;
using ControllerOutputs = std::array<double, kControllerOutputs>;

// the network's raw outputs, each in (-1, 1); genome must hold kGenomeSize values
ControllerOutputs controller_forward(std::span<const double> genome, const ControllerInputs& in);

// true when genome has kGenomeSize finite values within [kGenomeLower, kGenomeUpper]; otherwise
// false with the reason in *why
bool genome_is_valid(std::span<const double> genome, std::string* why);

}  // namespace ruda
