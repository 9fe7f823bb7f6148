# Every standard MPEG-4 feature point (ISO/IEC 14496-2 Annex C): groups 2 to 11, 84 points.
# The thesis admits the lip editor only when all of them are defined. Format: docs/point-profiles.md.
name: All 84 MPEG-4 points
description: Every standard feature point, groups 2 to 11
group 2
group 3
group 4
group 5
group 6
group 7
group 8
group 9
group 10
group 11
