#pragma once

#include "core/nav/nmea_data.h"

#include <string>

namespace lookout {

// Lookout's targets as sentences for the bridge network, the way a radar's ARPA gives them to
// an ECDIS or OpenCPN (GUIDE §10).
struct TargetSentenceOptions {
  // Talker of the sentences. "RA" (radar/ARPA) is what radar_pi sends and what chart plotters
  // list tracked targets under; OpenCPN reads any two characters before "TTM"/"TLL".
  std::string talker = "RA";
  // Throws lookout::Error unless the talker is two upper-case letters or digits.
  void Check() const;
};

// "$RATTM,01,1.25,045.0,T,12.3,270.0,T,0.30,4.5,N,CAM01,T,,123519.00,A*75": all 15 fields of
// IEC 61162-1 TTM, distances in nautical miles and speeds in knots (units N). Bearing and course
// are wrapped into 0..360; missing values (speed, course, CPA, TCPA, time) are empty fields.
// The name loses reserved characters and is cut to 20 characters (OpenCPN's limit) or to what
// keeps the sentence within 82 characters. Throws lookout::Error for a number outside 0..99 or a
// distance, speed or CPA outside what the fields carry (0..999.99 NM, 0..999.9 kn).
std::string EncodeTtm(const TtmData& target, const TargetSentenceOptions& options = {});

// "$RATLL,01,5603.3700,N,01859.9760,E,ALPHA,015200.36,T,*hh": position as ddmm.mmmm and
// dddmm.mmmm (0.2 m), name as for TTM. Throws lookout::Error for a number outside 0..99 or a
// position off the globe.
std::string EncodeTll(const TllData& target, const TargetSentenceOptions& options = {});

// The TTM for a dropped track: status L with distance 0, as radar_pi sends it; OpenCPN removes
// the target at once.
TtmData DroppedTargetTtm(int number, const std::string& name, const std::optional<UtcTime>& utc);

}  // namespace lookout
