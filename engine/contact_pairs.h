// Predefined contact pairs that restate a model's own contacts.
//
// Every step, mj_collision's broad phase finds which geoms may touch: it projects the bodies'
// boxes on their principal axis (an eigen-decomposition) and sorts them. With <option
// collision="predefined"> MuJoCo skips that and tests only the <contact><pair> list, which for
// a robot whose only contacts are its geoms against the floor is a short, fixed list
// (models/hexapod.xml: 25 pairs; the broad phase was 12 % of the servo step, models/README.md).
// The pairs then must be those contacts, or the geoms' contype/conaffinity (what DART and the
// contact rule read) would say one thing and MuJoCo do another; a pair also carries its own
// friction, condim, solref, solimp, margin and gap, which MuJoCo does not take from the geoms.
#pragma once

#include <mujoco/mujoco.h>

namespace ruda {

// with collision="predefined": checks that m's pairs are exactly the geom pairs MuJoCo's own
// filter lets collide (contype/conaffinity, not one weld body, not parent and child, no
// excluded bodies), each once, and that each pair's contact parameters are the ones MuJoCo
// mixes from its two geoms. Any other collision mode: nothing to check. throws MujocoError
// naming the first pair (or the missing one) that breaks it
void check_pairs_restate_geoms(const mjModel* m);

}  // namespace ruda
