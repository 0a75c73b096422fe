#pragma once

#include "core/io/nav_log.h"
#include "core/sim/scene.h"

#include <vector>

namespace lookout {

// The bridge network of the simulated own ship (issue 18): what its GNSS receiver, its gyro
// compass and the AIS stations of the targets that carry one send, as received sentences with
// their receive times on the scenario's clock (the frames' clock), for nav.nmea.
//  - GNSS, 1 Hz at whole seconds, received gnss_latency_s after its fix: $GPRMC, $GPVTG, $GPGGA
//    (position, course over ground, speed over ground, with the scenario's sensor errors).
//  - Gyro, 10 Hz, received gyro_latency_s after its sample: $HEHDT (the heading, yaw included:
//    the world frame's Z) and $HEROT.
//  - AIS: !AIVDM position reports (message 1 for class A, 18 for class B) every interval_s from
//    a phase drawn per station, each position off by the station's GNSS error, received 0.2-1 s
//    after the fix it reports (the slot's latency); static data (message 5, or 24 parts A and B)
//    just after every sixth report, from the first. Channels A and B alternate.
// Every error and delay is a hash of (seed, station, sentence), so any window of time gives the
// same sentences as the whole run cut to it.

// Sentences received in [from_s, to_s), in time order.
std::vector<TimedSentence> SimulateNavSentences(const SceneModel& scene, double from_s,
                                                double to_s);

}  // namespace lookout
