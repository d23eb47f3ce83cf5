// Mitsuba 0.6's daylight emitters: `sun`, `sky` and `sunsky`.
#pragma once

#include <memory>
#include <vector>

#include "renderer/lights/light.h"
#include "renderer/scene/loader/scene_object.h"

namespace bdlc {

// The lights an emitter of type sun, sky or sunsky stands for: the sky as an
// environment map of the Hosek–Wilkie model (as Mitsuba rasterises it), the
// sun as a disc of uniform radiance at infinity (Mitsuba rasterises it into
// the map; a disc of its own is sampled exactly, with the same power), or
// as a directional light when sun_radius_scale is 0. Bad parameters fail
// naming the emitter and the field.
std::vector<std::unique_ptr<Light>> BuildDaylight(const SceneObject& e);

}  // namespace bdlc
