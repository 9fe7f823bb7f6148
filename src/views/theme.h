#pragma once

class QApplication;

namespace fdp {

// Fusion with a dark palette, like the viewports of Blender and Maya: the model, not the chrome, is bright.
void applyDarkTheme(QApplication& app);

}  // namespace fdp
