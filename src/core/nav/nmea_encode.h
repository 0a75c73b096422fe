#pragma once

#include "core/nav/nmea_data.h"

#include <string>

namespace lookout {

// Own-ship sentences out: the inverse of DecodeNmeaSentence for what a GNSS receiver (RMC,
// GGA, VTG) and a gyro compass (HDT, ROT) send. The simulator writes its nav.nmea with them.
// `talker` is two characters ("GP", "HE"). Positions go as ddmm.mmmmm (2 cm), times as
// hhmmss.ss, angles and speeds with one decimal (ROT two); empty optionals are empty fields.
// Throws lookout::Error for a talker that is not two characters or a value outside its field
// (latitude 95, a negative speed).

// RMC with status A (V when !valid) and mode indicator A (N when !valid): 12 fields (NMEA 2.3+).
std::string EncodeRmc(const RmcData& data, const std::string& talker = "GP");
// GGA, 14 fields; altitude in metres, geoid separation empty.
std::string EncodeGga(const GgaData& data, const std::string& talker = "GP");
// VTG with the true course and both speeds (knots and km/h), mode A: 9 fields.
std::string EncodeVtg(const VtgData& data, const std::string& talker = "GP");
// HDT.
std::string EncodeHdt(const HdtData& data, const std::string& talker = "HE");
// ROT with status A (V when !valid).
std::string EncodeRot(const RotData& data, const std::string& talker = "HE");

}  // namespace lookout
