#include "fap_table.h"

#include <array>

namespace fdp::motion {

namespace {

using G = FapGroup;
using U = FapUnit;

constexpr glm::vec3 kUp{0, 1, 0}, kDown{0, -1, 0}, kLeft{1, 0, 0}, kRight{-1, 0, 0}, kForward{0, 0, 1};
constexpr glm::vec3 kAxisX{1, 0, 0}, kAxisY{0, 1, 0}, kAxisZ{0, 0, 1}, kNone{0, 0, 0};

constexpr FapInfo fap(int number, std::string_view name, std::string_view description, U unit, bool bidirectional,
                      glm::vec3 direction, std::string_view point, G group, float full, float min, float max)
{
    FapInfo info;
    info.number = number;
    info.name = name;
    info.description = description;
    info.unit = unit;
    info.bidirectional = bidirectional;
    info.rotation = false;
    info.direction = direction;
    info.point = point;
    info.group = group;
    info.fullValue = full;
    info.minValue = min;
    info.maxValue = max;
    return info;
}

constexpr FapInfo turn(int number, std::string_view name, std::string_view description, bool bidirectional,
                       glm::vec3 axis, std::string_view point, G group, float full, float range)
{
    FapInfo info = fap(number, name, description, U::AU, bidirectional, axis, point, group, full,
                       bidirectional ? -range : 0.0f, range);
    info.rotation = true;
    return info;
}

// Full values: a strong but natural extreme. The lips meet in the neutral face, so the FAPs that move one lip
// towards the other are stored at their opening (negative) value; see docs/motion-cloning.md.
constexpr std::array<FapInfo, kLowLevelFapCount> kFaps = {
    fap(3, "open_jaw", "Vertical jaw displacement", U::MNS, false, kDown, "2.1", G::Jaw, 1024, 0, 1500),
    fap(4, "lower_t_midlip", "Vertical top middle inner lip displacement", U::MNS, true, kDown, "2.2", G::Lips, -300,
        -600, 600),
    fap(5, "raise_b_midlip", "Vertical bottom middle inner lip displacement", U::MNS, true, kUp, "2.3", G::Lips, -300,
        -1000, 600),
    fap(6, "stretch_l_cornerlip", "Horizontal displacement of left inner lip corner", U::MW, true, kLeft, "2.4",
        G::Lips, 200, -400, 400),
    fap(7, "stretch_r_cornerlip", "Horizontal displacement of right inner lip corner", U::MW, true, kRight, "2.5",
        G::Lips, 200, -400, 400),
    fap(8, "lower_t_lip_lm", "Vertical displacement of midpoint between left corner and middle of top inner lip",
        U::MNS, true, kDown, "2.6", G::Lips, -300, -600, 600),
    fap(9, "lower_t_lip_rm", "Vertical displacement of midpoint between right corner and middle of top inner lip",
        U::MNS, true, kDown, "2.7", G::Lips, -300, -600, 600),
    fap(10, "raise_b_lip_lm", "Vertical displacement of midpoint between left corner and middle of bottom inner lip",
        U::MNS, true, kUp, "2.8", G::Lips, -300, -1000, 600),
    fap(11, "raise_b_lip_rm", "Vertical displacement of midpoint between right corner and middle of bottom inner lip",
        U::MNS, true, kUp, "2.9", G::Lips, -300, -1000, 600),
    fap(12, "raise_l_cornerlip", "Vertical displacement of left inner lip corner", U::MNS, true, kUp, "2.4", G::Lips,
        300, -600, 600),
    fap(13, "raise_r_cornerlip", "Vertical displacement of right inner lip corner", U::MNS, true, kUp, "2.5", G::Lips,
        300, -600, 600),
    fap(14, "thrust_jaw", "Depth displacement of jaw", U::MNS, false, kForward, "2.1", G::Jaw, 300, 0, 600),
    fap(15, "shift_jaw", "Side to side displacement of jaw", U::MW, true, kRight, "2.1", G::Jaw, 200, -400, 400),
    fap(16, "push_b_lip", "Depth displacement of bottom middle lip", U::MNS, true, kForward, "2.3", G::Lips, 300, -600,
        600),
    fap(17, "push_t_lip", "Depth displacement of top middle lip", U::MNS, true, kForward, "2.2", G::Lips, 300, -600,
        600),
    fap(18, "depress_chin", "Upward and compressing movement of the chin", U::MNS, true, kUp, "2.10", G::Jaw, 200, -420,
        420),
    fap(19, "close_t_l_eyelid", "Vertical displacement of top left eyelid", U::IRISD, true, kDown, "3.1", G::Eyes, 1024,
        -300, 1080),
    fap(20, "close_t_r_eyelid", "Vertical displacement of top right eyelid", U::IRISD, true, kDown, "3.2", G::Eyes,
        1024, -300, 1080),
    fap(21, "close_b_l_eyelid", "Vertical displacement of bottom left eyelid", U::IRISD, true, kUp, "3.3", G::Eyes, 300,
        -300, 600),
    fap(22, "close_b_r_eyelid", "Vertical displacement of bottom right eyelid", U::IRISD, true, kUp, "3.4", G::Eyes,
        300, -300, 600),
    turn(23, "yaw_l_eyeball", "Horizontal orientation of left eyeball", true, kAxisY, "3.5", G::Eyes, 40000, 70000),
    turn(24, "yaw_r_eyeball", "Horizontal orientation of right eyeball", true, kAxisY, "3.6", G::Eyes, 40000, 70000),
    turn(25, "pitch_l_eyeball", "Vertical orientation of left eyeball", true, kAxisX, "3.5", G::Eyes, 30000, 60000),
    turn(26, "pitch_r_eyeball", "Vertical orientation of right eyeball", true, kAxisX, "3.6", G::Eyes, 30000, 60000),
    fap(27, "thrust_l_eyeball", "Depth displacement of left eyeball", U::ES, true, kForward, "3.5", G::Eyes, 40, -100,
        100),
    fap(28, "thrust_r_eyeball", "Depth displacement of right eyeball", U::ES, true, kForward, "3.6", G::Eyes, 40, -100,
        100),
    fap(29, "dilate_l_pupil", "Dilation of left pupil", U::IRISD, true, kNone, "3.5", G::Eyes, 200, -300, 300),
    fap(30, "dilate_r_pupil", "Dilation of right pupil", U::IRISD, true, kNone, "3.6", G::Eyes, 200, -300, 300),
    fap(31, "raise_l_i_eyebrow", "Vertical displacement of left inner eyebrow", U::ENS, true, kUp, "4.1", G::Brows, 200,
        -400, 600),
    fap(32, "raise_r_i_eyebrow", "Vertical displacement of right inner eyebrow", U::ENS, true, kUp, "4.2", G::Brows,
        200, -400, 600),
    fap(33, "raise_l_m_eyebrow", "Vertical displacement of left middle eyebrow", U::ENS, true, kUp, "4.3", G::Brows,
        200, -400, 600),
    fap(34, "raise_r_m_eyebrow", "Vertical displacement of right middle eyebrow", U::ENS, true, kUp, "4.4", G::Brows,
        200, -400, 600),
    fap(35, "raise_l_o_eyebrow", "Vertical displacement of left outer eyebrow", U::ENS, true, kUp, "4.5", G::Brows, 200,
        -400, 600),
    fap(36, "raise_r_o_eyebrow", "Vertical displacement of right outer eyebrow", U::ENS, true, kUp, "4.6", G::Brows,
        200, -400, 600),
    fap(37, "squeeze_l_eyebrow", "Horizontal displacement of left eyebrow", U::ES, true, kRight, "4.1", G::Brows, 80,
        -150, 150),
    fap(38, "squeeze_r_eyebrow", "Horizontal displacement of right eyebrow", U::ES, true, kLeft, "4.2", G::Brows, 80,
        -150, 150),
    fap(39, "puff_l_cheek", "Horizontal displacement of left cheek", U::ES, true, kLeft, "5.1", G::Cheeks, 100, -100,
        200),
    fap(40, "puff_r_cheek", "Horizontal displacement of right cheek", U::ES, true, kRight, "5.2", G::Cheeks, 100, -100,
        200),
    fap(41, "lift_l_cheek", "Vertical displacement of left cheek", U::ENS, false, kUp, "5.3", G::Cheeks, 200, 0, 400),
    fap(42, "lift_r_cheek", "Vertical displacement of right cheek", U::ENS, false, kUp, "5.4", G::Cheeks, 200, 0, 400),
    fap(43, "shift_tongue_tip", "Horizontal displacement of tongue tip", U::MW, true, kRight, "6.1", G::Tongue, 150,
        -300, 300),
    fap(44, "raise_tongue_tip", "Vertical displacement of tongue tip", U::MNS, true, kUp, "6.1", G::Tongue, 300, -300,
        600),
    fap(45, "thrust_tongue_tip", "Depth displacement of tongue tip", U::MW, true, kForward, "6.1", G::Tongue, 150, -300,
        300),
    fap(46, "raise_tongue", "Vertical displacement of tongue", U::MNS, true, kUp, "6.2", G::Tongue, 200, -300, 400),
    turn(47, "tongue_roll", "Rolling of the tongue into U shape", false, kAxisZ, "6.3", G::Tongue, 30000, 60000),
    turn(48, "head_pitch", "Head pitch angle from top of spine", true, kAxisX, "7.1", G::Head, 25000, 60000),
    turn(49, "head_yaw", "Head yaw angle from top of spine", true, kAxisY, "7.1", G::Head, 30000, 80000),
    turn(50, "head_roll", "Head roll angle from top of spine", true, kAxisZ, "7.1", G::Head, 20000, 50000),
    fap(51, "lower_t_midlip_o", "Vertical top middle outer lip displacement", U::MNS, true, kDown, "8.1", G::Lips, -300,
        -600, 600),
    fap(52, "raise_b_midlip_o", "Vertical bottom middle outer lip displacement", U::MNS, true, kUp, "8.2", G::Lips,
        -300, -1000, 600),
    fap(53, "stretch_l_cornerlip_o", "Horizontal displacement of left outer lip corner", U::MW, true, kLeft, "8.3",
        G::Lips, 200, -400, 400),
    fap(54, "stretch_r_cornerlip_o", "Horizontal displacement of right outer lip corner", U::MW, true, kRight, "8.4",
        G::Lips, 200, -400, 400),
    fap(55, "lower_t_lip_lm_o", "Vertical displacement of midpoint between left corner and middle of top outer lip",
        U::MNS, true, kDown, "8.5", G::Lips, -300, -600, 600),
    fap(56, "lower_t_lip_rm_o", "Vertical displacement of midpoint between right corner and middle of top outer lip",
        U::MNS, true, kDown, "8.6", G::Lips, -300, -600, 600),
    fap(57, "raise_b_lip_lm_o", "Vertical displacement of midpoint between left corner and middle of bottom outer lip",
        U::MNS, true, kUp, "8.7", G::Lips, -300, -1000, 600),
    fap(58, "raise_b_lip_rm_o", "Vertical displacement of midpoint between right corner and middle of bottom outer lip",
        U::MNS, true, kUp, "8.8", G::Lips, -300, -1000, 600),
    fap(59, "raise_l_cornerlip_o", "Vertical displacement of left outer lip corner", U::MNS, true, kUp, "8.3", G::Lips,
        300, -600, 600),
    fap(60, "raise_r_cornerlip_o", "Vertical displacement of right outer lip corner", U::MNS, true, kUp, "8.4", G::Lips,
        300, -600, 600),
    fap(61, "stretch_l_nose", "Horizontal displacement of left side of nose", U::ENS, true, kLeft, "9.1", G::Nose, 100,
        -150, 200),
    fap(62, "stretch_r_nose", "Horizontal displacement of right side of nose", U::ENS, true, kRight, "9.2", G::Nose,
        100, -150, 200),
    fap(63, "raise_nose", "Vertical displacement of nose tip", U::ENS, true, kUp, "9.3", G::Nose, 100, -150, 200),
    fap(64, "bend_nose", "Horizontal displacement of nose tip", U::ENS, true, kRight, "9.3", G::Nose, 100, -200, 200),
    fap(65, "raise_l_ear", "Vertical displacement of left ear", U::ENS, true, kUp, "10.1", G::Ears, 100, -200, 200),
    fap(66, "raise_r_ear", "Vertical displacement of right ear", U::ENS, true, kUp, "10.2", G::Ears, 100, -200, 200),
    fap(67, "pull_l_ear", "Horizontal displacement of left ear", U::ENS, true, kLeft, "10.3", G::Ears, 100, -200, 200),
    fap(68, "pull_r_ear", "Horizontal displacement of right ear", U::ENS, true, kRight, "10.4", G::Ears, 100, -200,
        200),
};

const std::array<FapInfo, kLowLevelFapCount>& table() { return kFaps; }

}  // namespace

std::span<const FapInfo> lowLevelFaps() { return table(); }

const FapInfo* findFap(int number)
{
    if (number < kFirstLowLevelFap || number > kLastFap)
        return nullptr;
    return &table()[std::size_t(number - kFirstLowLevelFap)];
}

const FapInfo* findFap(std::string_view name)
{
    for (const FapInfo& info : table())
        if (info.name == name)
            return &info;
    return nullptr;
}

std::string_view unitName(FapUnit unit)
{
    switch (unit) {
        case FapUnit::MNS: return "MNS";
        case FapUnit::MW: return "MW";
        case FapUnit::ES: return "ES";
        case FapUnit::ENS: return "ENS";
        case FapUnit::IRISD: return "IRISD";
        case FapUnit::AU: return "AU";
    }
    return "";
}

std::string_view groupName(FapGroup group)
{
    switch (group) {
        case FapGroup::Jaw: return "Jaw";
        case FapGroup::Lips: return "Lips";
        case FapGroup::Eyes: return "Eyes";
        case FapGroup::Brows: return "Brows";
        case FapGroup::Cheeks: return "Cheeks";
        case FapGroup::Tongue: return "Tongue";
        case FapGroup::Head: return "Head";
        case FapGroup::Nose: return "Nose";
        case FapGroup::Ears: return "Ears";
    }
    return "";
}

}  // namespace fdp::motion
