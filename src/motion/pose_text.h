#pragma once

// FAP values and FAP lists as a user types them on the command line (fdptool clone --pose, --faps; fdptool
// render --pose). FAPs are named by number (3..68) or by their standard name (open_jaw), case-insensitively.

#include "motion_set.h"

#include <string>
#include <string_view>
#include <vector>

namespace fdp::motion {

struct PoseText {
    Pose pose;
    bool ok = false;
    // When !ok: what is wrong and where, 1-based character position in the text, e.g.
    // "at character 8 ('opne_jaw=600'): unknown FAP 'opne_jaw'".
    std::string error;
};

// "3=600,12=200", "open_jaw=600, stretch_l_cornerlip=-100". Items are separated by commas (blanks around them are
// allowed); each is FAP=VALUE with a finite decimal value. A FAP given twice is an error. An empty text is an
// error too.
PoseText parsePose(std::string_view text);

struct FapListText {
    std::vector<int> faps;  // ascending, unique
    bool ok = false;
    std::string error;  // as PoseText::error
};

// "3,4,open_jaw", "3-18" (a range of numbers), "lips" (a group of fap_table.h, by groupName). Items are separated
// by commas.
FapListText parseFapList(std::string_view text);

}  // namespace fdp::motion
