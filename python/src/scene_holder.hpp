#pragma once
// What a Python Scene holds: the C++ Scene and whether code changed it.
#include "kiesel/core/scene.hpp"

namespace kiesel::python {

struct SceneHolder {
    Scene scene;
    bool changed = false;
    // Before the first change: the YAML text no longer describes the scene, so it is dropped (the
    // results file of a run then holds no scene text rather than a wrong one).
    void touch() {
        scene.source_text.clear();
        changed = true;
    }
};

}  // namespace kiesel::python
