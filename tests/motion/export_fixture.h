#pragma once
// A small hand-made face for the export tests: a skin quad (4 vertices, one split at a texture seam in the render
// mesh), an eyelid triangle and a surface nothing moves, with a MotionSet of two FAPs and a 3-keyframe sequence.
// No dependence on the guide face or on cloning.

#include "motion/expressions.h"
#include "motion/motion_set.h"
#include "vrml/scene.h"

#include <vector>

namespace fdp::motion::test {

inline vrml::Scene exportScene()
{
    vrml::Scene scene;
    vrml::Surface skin;
    skin.name = "Skin";
    skin.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    skin.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    // Five render vertices: vertex 0 is split (two texture coordinates).
    skin.render.positionOf = {0, 1, 2, 3, 0};
    skin.render.normals.assign(5, glm::vec3(0, 0, 1));
    skin.render.texCoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0}};
    skin.render.triangles = {{{0, 1, 2}}, {{4, 2, 3}}};
    skin.hasMaterial = true;
    skin.material.diffuseColor = {0.8f, 0.6f, 0.5f};
    vrml::Surface lid;
    lid.name = "LeftLid";
    lid.positions = {{2, 0, 0}, {3, 0, 0}, {2.5f, 1, 0}};
    lid.triangles = {{{0, 1, 2}}};
    lid.render.positionOf = {0, 1, 2};
    lid.render.normals.assign(3, glm::vec3(0, 0, 1));
    vrml::Surface still;
    still.name = "Hair";
    still.positions = {{0, 2, 0}, {1, 2, 0}, {0, 3, 0}};
    still.triangles = {{{0, 1, 2}}};
    still.render.positionOf = {0, 1, 2};
    still.render.normals.assign(3, glm::vec3(0, 0, 1));
    scene.surfaces = {skin, lid, still};
    return scene;
}

// FAP 3 (open_jaw, full value 1024) stored at 512: skin vertices 0 and 1 move down by 0.25 there. FAP 19
// (close_t_l_eyelid) moves the lid's apex down by 0.5 at its stored value. Both also name a zero offset on the
// still surface, which must not count as moving it.
inline MotionSet exportMotion()
{
    MotionSet motion;
    motion.surfaces = {{"Skin", 4}, {"LeftLid", 3}, {"Hair", 3}};
    MorphTarget jaw;
    jaw.fap = 3;
    jaw.value = 512.0f;
    jaw.surfaces = {{0, {0, 1}, {{0, -0.25f, 0}, {0, -0.25f, 0}}}, {2, {0}, {{0, 0, 0}}}};
    MorphTarget lid;
    lid.fap = 19;
    lid.value = 1024.0f;
    lid.surfaces = {{1, {2}, {{0, -0.5f, 0}}}};
    motion.targets = {jaw, lid};
    return motion;
}

inline std::vector<Keyframe> exportKeyframes()
{
    std::vector<Keyframe> k(3);
    k[0].time = 0.0f;
    k[1].time = 1.0f;
    k[1].pose[3] = 1024.0f;
    k[2].time = 2.0f;
    k[2].pose[19] = 512.0f;
    return k;
}

}  // namespace fdp::motion::test
