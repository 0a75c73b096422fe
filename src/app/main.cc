// lookout-gui: the desktop application. Everything lives in lookout_gui (gui/application.h).
#include "gui/application.h"

int main(int argc, char** argv) { return lookout::gui::RunApplication(argc, argv); }
