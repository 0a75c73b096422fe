#pragma once

namespace lookout::gui {

// The whole of `lookout-gui [RECORDING] [--screenshot FILE.png --after-frames N]
// [--palette day|dusk|night]` and `lookout-gui --live LEFT_SPEC RIGHT_SPEC [--rig RIG.yaml]`:
// creates the QApplication, parses the command line, opens the recording (or the demo,
// generated on first use) or connects the cameras, and runs the event loop. Returns the exit
// code: 0 on success, 1 on an error in screenshot mode, 2 on a bad command line.
int RunApplication(int argc, char** argv);

}  // namespace lookout::gui
