# The points Facial Motion Cloning uses as correspondences, on the best evidence available
# (shared/mpeg4-feature-points.md, section 4.3: visage's setNormFactors, which "supports algorithms that
# normalize the face, such as facial motion cloning"). Standard points only; visage's group 12 is left out.
# This is not Pandzic's own list, which is unconfirmed. Format: docs/point-profiles.md.
name: FMC correspondences
description: visage's normalizing points and FAPU inputs (facts file 4.3), 55 points

# Points given normalizing = 1
2.1-2.14
3.1-3.4, 3.7, 3.8, 3.11, 3.12
4.1-4.6
5.1-5.4
8.1-8.8
9.1-9.3, 9.6, 9.7, 9.15
10.7-10.10
11.1-11.3

# FAPU inputs not already above: the pupils (ES0, IRISD0, ENS0). The fallbacks 3.13 and 3.14 are read only
# when a primary input is missing, so they are not required.
3.5, 3.6
