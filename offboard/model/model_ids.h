// offboard/model/model_ids.h — finding the named objects of a compiled HRP-2.
//
// Owns the names the rest of the project relies on (sites, bodies, the sole
// geoms, the floor, the table, the mocap targets, the keyframe, the IMU
// sensors) in one place: a renamed object in the XML fails here, at load
// time, with its name. Read-only on the model.
#pragma once

#include <mujoco/mujoco.h>

#include "offboard/model/hrp2_model.h"

namespace hrp2::model {

Expected<Hrp2Ids> findIds(const mjModel* m, Scene scene);

}  // namespace hrp2::model
