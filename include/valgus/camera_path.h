#pragma once
// The camera of one frame of an animated scene (Scene::camera_animation).
#include <valgus/scene.h>

namespace valgus {

// `camera` is the scene's (Scene::camera), `animation` its
// Scene::camera_animation. Frame 0 of a turntable is `camera` itself; without
// animation every frame has `camera`. Throws valgus::Error naming the frame if
// the interpolated camera has no view direction (eye = target) or its up is
// parallel to it.
Camera camera_at_frame(const Camera& camera, const CameraAnimation& animation, int frame);

}  // namespace valgus
