#pragma once
// The OpenGL context every window asks for: 3.3 core with a depth buffer. Set as the default
// before the QApplication exists (main.cpp and the tests' main).
#include <QSurfaceFormat>

inline QSurfaceFormat kiesel_surface_format() {
    QSurfaceFormat f;
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setSamples(0);
    return f;
}
