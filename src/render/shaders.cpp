#include "gl_program.h"

#include <vector>

namespace fdp::render {

namespace {

// The info log of a shader or a program, read through the matching pair of GL calls.
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint id, GetIv getIv, GetLog getLog)
{
    GLint length = 0;
    getIv(id, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(length > 0 ? length : 1), '\0');
    getLog(id, GLsizei(log.size()), nullptr, log.data());
    return log.data();
}

GLuint compile(const GladGLContext& gl, GLenum type, const char* source, const char* name, std::string* error)
{
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE)
        return shader;
    if (error)
        *error = std::string("compiling the ") + name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                 " shader: " + infoLog(shader, gl.GetShaderiv, gl.GetShaderInfoLog);
    gl.DeleteShader(shader);
    return 0;
}

}  // namespace

bool GlProgram::build(const GladGLContext& gl, const char* name, const char* vertexSource, const char* fragmentSource,
                      std::string* error)
{
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertexSource, name, error);
    if (!vs)
        return false;
    const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragmentSource, name, error);
    if (!fs) {
        gl.DeleteShader(vs);
        return false;
    }
    m_id = gl.CreateProgram();
    gl.AttachShader(m_id, vs);
    gl.AttachShader(m_id, fs);
    gl.LinkProgram(m_id);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(m_id, GL_LINK_STATUS, &ok);
    if (ok == GL_TRUE)
        return true;
    if (error)
        *error =
            std::string("linking the ") + name + " shaders: " + infoLog(m_id, gl.GetProgramiv, gl.GetProgramInfoLog);
    gl.DeleteProgram(m_id);
    m_id = 0;
    return false;
}

void GlProgram::destroy(const GladGLContext& gl)
{
    if (m_id)
        gl.DeleteProgram(m_id);
    m_id = 0;
    m_locations.clear();
}

GLint GlProgram::location(const GladGLContext& gl, const char* uniform)
{
    const auto it = m_locations.find(uniform);
    if (it != m_locations.end())
        return it->second;
    const GLint loc = gl.GetUniformLocation(m_id, uniform);
    m_locations.emplace(uniform, loc);
    return loc;
}

// Projects a world point to the screen and computes a depth pulled towards the viewer by `pullPixels` device
// pixels' worth of world distance at that point. The pull scales with the pixel size, so it is the same on a
// 2 cm and a 2 m model.
const std::string kAnchorGlsl = R"(
uniform mat4 uViewProjection;
uniform mat4 uView;
uniform mat4 uProjection;
uniform vec2 uViewport;  // device pixels

// xy: NDC of the point, z: pulled NDC depth; w < 0 when the point is behind the camera.
vec4 screenAnchor(vec3 world, float pullPixels)
{
    vec4 clip = uViewProjection * vec4(world, 1.0);
    if (clip.w <= 1e-6)
        return vec4(0.0, 0.0, 0.0, -1.0);
    vec4 eye = uView * vec4(world, 1.0);
    bool perspective = uProjection[3][3] == 0.0;
    float pixelWorld = 2.0 * (perspective ? -eye.z : 1.0) / (uProjection[1][1] * uViewport.y);
    eye.z += pullPixels * pixelWorld;
    if (perspective)
        eye.z = min(eye.z, 0.5 * (uView * vec4(world, 1.0)).z);
    vec4 pulled = uProjection * eye;
    return vec4(clip.xy / clip.w, clamp(pulled.z / pulled.w, -1.0, 1.0), 1.0);
}

uniform sampler2D uSceneDepth;  // window depth of the meshes drawn so far
uniform float uHiddenOpacity;   // x-ray: how a marker behind the mesh is drawn; 0 hides it

// How far a marker's depth is pulled towards the viewer, in device pixels' worth: its vertex lies on the surface,
// so the depth buffer at its pixel equals its own depth up to the slope of the triangles around it.
float markerPull(float radius, float dpr)
{
    return radius + 4.0 * dpr;
}

// 1 when the anchor is in front of the scene at its own pixel, uHiddenOpacity when it is behind, 0 behind the
// camera. A marker is shown or hidden whole, never cut by the surface around its vertex.
float visibility(vec4 anchor)
{
    if (anchor.w < 0.0)
        return 0.0;
    ivec2 p = ivec2(floor((anchor.xy * 0.5 + 0.5) * uViewport));
    if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, ivec2(uViewport))))
        return 1.0;
    float scene = texelFetch(uSceneDepth, p, 0).r;
    return anchor.z * 0.5 + 0.5 <= scene ? 1.0 : uHiddenOpacity;
}

// visibility(), or 1 for a marker drawn on top (Marker::onTop: onTop > 0.5) unless it is behind the camera.
float visibility(vec4 anchor, float onTop)
{
    return onTop > 0.5 && anchor.w >= 0.0 ? 1.0 : visibility(anchor);
}
)";

namespace shaders {

const char* const kFullscreenVertex = R"(#version 330 core
out vec2 vUv;
void main()
{
    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    vUv = 0.5 * p + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColor;
void main()
{
    // Half a step of ordered noise keeps the slow gradient from banding in 8 bits.
    float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))) - 0.5;
    fragColor = vec4(mix(uBottom, uTop, vUv.y) + noise / 255.0, 1.0);
}
)";

const char* const kPresentFragment = R"(#version 330 core
uniform sampler2D uImage;
out vec4 fragColor;
void main()
{
    fragColor = texelFetch(uImage, ivec2(gl_FragCoord.xy), 0);
}
)";

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;
layout(location = 3) in vec4 aColor;
uniform mat4 uViewProjection;
uniform mat4 uView;
uniform vec4 uClipPlane;  // world space; geometry where dot(plane, p) < 0 is cut away
out vec3 vViewPos;
out vec3 vNormal;
out vec2 vTexCoord;
out vec4 vColor;
void main()
{
    gl_ClipDistance[0] = dot(uClipPlane, vec4(aPosition, 1.0));
    vViewPos = (uView * vec4(aPosition, 1.0)).xyz;
    vNormal = mat3(uView) * aNormal;  // the view is a rigid motion
    vTexCoord = aTexCoord;
    vColor = aColor;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

const char* const kMeshFragment = R"(#version 330 core
in vec3 vViewPos;
in vec3 vNormal;
in vec2 vTexCoord;
in vec4 vColor;
uniform int uShading;  // 0: unlit (no Material), 1: VRML97 lighting, 2: clay
uniform vec3 uDiffuse;
uniform float uAmbientIntensity;
uniform vec3 uEmissive;
uniform vec3 uSpecular;
uniform float uShininess;
uniform float uAlpha;
uniform bool uUseColor;
uniform bool uUseTexture;
uniform bool uTextureModulates;  // intensity (grey) textures modulate, RGB textures replace the diffuse colour
uniform sampler2D uTexture;
uniform bool uOrtho;
out vec4 fragColor;

// Towards the lights, in view space (the camera looks along -z, y up). The key is a headlight tilted up and to
// the left so that the brow, nose and lips model; the fill from the lower right opens the shadow side.
const vec3 kKey = normalize(vec3(-0.45, 0.50, 0.85));
const vec3 kFill = normalize(vec3(0.70, -0.20, 0.60));
const float kKeyIntensity = 0.75;
const float kFillIntensity = 0.28;

vec3 vrmlLight(vec3 n, vec3 v, vec3 l, float intensity, float ambient, vec3 diffuse)
{
    float ndl = max(dot(n, l), 0.0);
    vec3 c = intensity * (ambient * uAmbientIntensity * diffuse + ndl * diffuse);
    if (ndl > 0.0) {
        vec3 h = normalize(l + v);
        c += intensity * uSpecular * pow(max(dot(n, h), 0.0), max(uShininess * 128.0, 1.0));
    }
    return c;
}

vec3 clay(vec3 n, vec3 v)
{
    const vec3 albedo = vec3(0.30, 0.30, 0.29);  // linear; about 0.58 grey on screen
    float hemi = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.10, 0.10, 0.11), vec3(0.30, 0.31, 0.33), hemi);
    float key = max(dot(n, kKey), 0.0);
    float fill = max(dot(n, kFill), 0.0);
    vec3 light = ambient + vec3(1.00, 0.98, 0.95) * 1.35 * key + vec3(0.85, 0.90, 1.0) * 0.40 * fill;
    float spec = 0.05 * pow(max(dot(n, normalize(kKey + v)), 0.0), 24.0);
    float rim = 0.10 * pow(1.0 - max(dot(n, v), 0.0), 3.0);
    vec3 linear = albedo * light + spec + rim;
    return pow(linear, vec3(1.0 / 2.2));
}

void main()
{
    vec3 v = uOrtho ? vec3(0.0, 0.0, 1.0) : normalize(-vViewPos);
    vec3 n = vNormal;
    if (dot(n, n) < 1e-12) {
        n = normalize(cross(dFdx(vViewPos), dFdy(vViewPos)));
        if (dot(n, v) < 0.0)
            n = -n;
    } else {
        n = normalize(n);
        if (!gl_FrontFacing)
            n = -n;  // two-sided lighting: the back of a face is lit as its own front
    }

    vec3 diffuse = uUseColor ? vColor.rgb : uDiffuse;
    float alpha = uAlpha;
    if (uUseTexture) {
        vec4 t = texture(uTexture, vTexCoord);
        diffuse = uTextureModulates ? diffuse * t.rgb : t.rgb;
        alpha *= t.a;
    }

    vec3 color;
    if (uShading == 0)
        color = diffuse;
    else if (uShading == 2)
        color = clay(n, v);
    else
        color = uEmissive + vrmlLight(n, v, kKey, kKeyIntensity, 1.0, diffuse) +
                vrmlLight(n, v, kFill, kFillIntensity, 0.0, diffuse);
    fragColor = vec4(clamp(color, 0.0, 1.0), alpha);
}
)";

// Edges, lines and points. Optional per-vertex colour; a depth cue dims what is far so that an all-edges
// wireframe still reads front from back.
const char* const kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 3) in vec4 aColor;
uniform mat4 uViewProjection;
uniform mat4 uView;
uniform vec4 uColor;
uniform bool uUseColor;
uniform vec2 uCueRange;  // view distances where the depth cue starts and ends
uniform float uCue;      // 0: none; otherwise how much of the alpha fades towards uCueRange.y
uniform float uPointSize;
uniform vec4 uClipPlane;  // as for meshes
out vec4 vColor;
void main()
{
    gl_ClipDistance[0] = dot(uClipPlane, vec4(aPosition, 1.0));
    float depth = -(uView * vec4(aPosition, 1.0)).z;
    float t = clamp((depth - uCueRange.x) / max(uCueRange.y - uCueRange.x, 1e-9), 0.0, 1.0);
    vColor = uUseColor ? vec4(aColor.rgb, aColor.a * uColor.a) : uColor;
    vColor.a *= 1.0 - uCue * t;
    gl_PointSize = uPointSize;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

const char* const kFlatFragment = R"(#version 330 core
in vec4 vColor;
uniform bool uRoundPoints;
uniform float uPointSize;
out vec4 fragColor;
void main()
{
    float a = 1.0;
    if (uRoundPoints) {
        float r = length(gl_PointCoord - 0.5) * uPointSize;
        a = clamp(0.5 * uPointSize - r + 0.5, 0.0, 1.0);
        if (a <= 0.0)
            discard;
    }
    fragColor = vec4(vColor.rgb, vColor.a * a);
}
)";

const std::string kMarkerVertexSource = "#version 330 core\n" + kAnchorGlsl + R"(
layout(location = 0) in vec3 aCenter;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aKind;
layout(location = 3) in vec4 aLook;  // scale of the size, halo, dim: the depth cues (marker_depth.h); on top
uniform float uRadius;  // device pixels: half the marker size before its scale
uniform float uDpr;
uniform float uPulse;   // 0..1
uniform float uHaloWidth;  // device-independent pixels
flat out int vKind;
flat out vec4 vColor;
flat out float vRadius;
flat out float vOpacity;
flat out float vHalo;  // device pixels of light ring outside the outline; 0: none
flat out float vDim;
out vec2 vLocal;  // device pixels from the centre, y up
void main()
{
    vKind = int(aKind + 0.5);
    vColor = aColor;
    float r = uRadius * aLook.x;
    vRadius = r;
    vHalo = aLook.y > 0.5 ? uHaloWidth * uDpr : 0.0;
    vDim = aLook.z;
    // How far each shape reaches beyond its radius, including its outline and a pixel for antialiasing.
    float reach = r + 2.5 * uDpr + 1.0;
    if (vKind == 1)
        reach = r * 1.25 * 1.12 + 6.0 * uDpr + 1.0;
    else if (vKind == 2 || vKind == 3)
        reach = r * 1.4 + 2.5 * uDpr + 1.0;
    else if (vKind == 4)
        reach = r * 1.55 + 2.5 * uDpr + 1.0;
    else if (vKind == 9)
        reach = r * 1.1 + 3.5 * uDpr + 1.0;
    reach += vHalo;
    // The pull of the depth test grows with the marker, so a large near marker is not hidden by the slope of the
    // surface around its own vertex.
    vec4 anchor = screenAnchor(aCenter, markerPull(r, uDpr));
    vOpacity = visibility(anchor, aLook.w);
    vec2 corner = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, (gl_VertexID & 2) == 0 ? -1.0 : 1.0);
    vLocal = corner * reach;
    gl_Position = vOpacity <= 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : vec4(anchor.xy + vLocal * 2.0 / uViewport, 0.0, 1.0);
}
)";
const char* const kMarkerVertex = kMarkerVertexSource.c_str();

// Each kind is a signed distance (device pixels, negative inside) filled with its colour and ringed by a dark
// outline, so that it reads on pale and dark skin alike.
const char* const kMarkerFragment = R"(#version 330 core
flat in int vKind;
flat in vec4 vColor;
flat in float vRadius;
flat in float vOpacity;
flat in float vHalo;
flat in float vDim;
in vec2 vLocal;
uniform float uDpr;
uniform float uPulse;
out vec4 fragColor;

float box(vec2 p, vec2 halfSize)
{
    vec2 d = abs(p) - halfSize;
    return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}

float triangle(vec2 p, float r)  // equilateral, pointing up, circumradius r
{
    const float k = sqrt(3.0);
    p.y += 0.25 * r;
    float s = r * 0.866;
    p.x = abs(p.x) - s;
    p.y = p.y + s / k;
    if (p.x + k * p.y > 0.0)
        p = vec2(p.x - k * p.y, -k * p.x - p.y) / 2.0;
    p.x -= clamp(p.x, -2.0 * s, 0.0);
    return -length(p) * sign(p.y);
}

void main()
{
    float r = vRadius;
    float len = length(vLocal);
    float outline = 1.25 * uDpr;
    vec4 fill = vColor;
    vec4 dark = vec4(0.04, 0.04, 0.05, 0.9);
    float d;
    if (vKind == 1) {  // Current: a larger pulsing disc inside a ring
        float beat = 0.5 + 0.5 * sin(6.2831853 * uPulse);
        float rc = r * 1.25 * (1.0 + 0.12 * beat);
        d = min(len - rc, abs(len - (rc + 3.5 * uDpr)) - 1.0 * uDpr);
        fill.rgb = mix(fill.rgb, vec3(1.0), 0.35 * beat);
    } else if (vKind == 2) {  // Candidate: a ring with a cross
        float rr = r * 1.25;
        float arm = 0.55 * rr;
        float w = 0.75 * uDpr;
        d = min(abs(len - rr) - 1.1 * uDpr, min(box(vLocal, vec2(arm, w)), box(vLocal, vec2(w, arm))));
    } else if (vKind == 3) {  // Attention: a warning triangle
        d = triangle(vLocal, r * 1.4);
    } else if (vKind == 4) {  // Hover: a thin ring around where a marker would sit
        d = abs(len - r * 1.5) - 0.75 * uDpr;
        outline = 1.0 * uDpr;
    } else if (vKind == 6 || vKind == 7) {  // LipUpper, LipLower: a small disc
        d = len - r * 0.55;
    } else if (vKind == 8) {  // LipDoubtful: a diamond, larger than the discs
        vec2 q = abs(vLocal);
        d = (q.x + q.y - r * 0.8 * 1.41421356) * 0.70710678;
    } else if (vKind == 9) {  // Selected: a ring around the lip vertex
        d = abs(len - r * 1.0) - 1.0 * uDpr;
        outline = 1.0 * uDpr;
    } else {  // Defined and Ghost: a disc
        d = len - r;
        if (vKind == 5)
            dark.a = 0.45;
    }
    // Behind the front marker of the hover cluster: greyer, darker and fainter, so the front one reads as nearer.
    float grey = dot(fill.rgb, vec3(0.299, 0.587, 0.114));
    fill.rgb = mix(fill.rgb, vec3(grey), 0.75 * vDim) * (1.0 - 0.35 * vDim);
    float coverage = clamp(0.5 - (d - outline), 0.0, 1.0);
    float inside = clamp(0.5 - d, 0.0, 1.0);
    vec4 c = mix(dark, fill, inside);
    c.a *= coverage;
    if (vHalo > 0.0) {  // the front marker: a light ring outside its dark outline
        float halo = clamp(0.5 - (d - outline - vHalo), 0.0, 1.0);
        vec4 light = vec4(0.97, 0.97, 0.92, 0.95 * halo);
        c = vec4(mix(light.rgb, c.rgb, c.a), c.a + light.a * (1.0 - c.a));
    }
    c.a *= vOpacity * (1.0 - 0.45 * vDim);
    if (c.a <= 0.0)
        discard;
    fragColor = c;
}
)";

const std::string kLabelVertexSource = "#version 330 core\n" + kAnchorGlsl + R"(
layout(location = 0) in vec3 aAnchor;
layout(location = 1) in vec2 aOffset;  // device pixels from the marker's centre to the cell's top-left, y down
layout(location = 2) in float aGlyph;
layout(location = 3) in vec3 aLook;  // its marker's radius (device pixels, scaled), dim and on top
uniform vec2 uCell;     // cell size in texels
uniform float uScale;   // device pixels per font pixel
uniform float uDpr;
flat out int vGlyph;
flat out float vOpacity;
out vec2 vTexel;        // position in the cell, texels, y down
void main()
{
    vGlyph = int(aGlyph + 0.5);
    vec2 corner = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1);
    vTexel = corner * uCell;
    vec4 anchor = screenAnchor(aAnchor, markerPull(aLook.x, uDpr));
    vOpacity = visibility(anchor, aLook.z) * (1.0 - 0.45 * aLook.y);
    vec2 pixel = aOffset + vTexel * uScale;
    gl_Position = vOpacity <= 0.0 ? vec4(2.0, 2.0, 2.0, 1.0)
                                  : vec4(anchor.xy + vec2(pixel.x, -pixel.y) * 2.0 / uViewport, 0.0, 1.0);
}
)";
const char* const kLabelVertex = kLabelVertexSource.c_str();

// Light glyphs with a one-texel dark outline taken from the neighbouring texels of the cell.
const char* const kLabelFragment = R"(#version 330 core
flat in int vGlyph;
flat in float vOpacity;
in vec2 vTexel;
uniform sampler2D uAtlas;  // R8, one row of cells
uniform vec2 uCell;
uniform vec3 uTextColor;
out vec4 fragColor;

float glyphAt(ivec2 t)
{
    if (t.x < 0 || t.y < 0 || t.x >= int(uCell.x) || t.y >= int(uCell.y))
        return 0.0;
    return texelFetch(uAtlas, ivec2(vGlyph * int(uCell.x) + t.x, t.y), 0).r;
}

void main()
{
    ivec2 t = ivec2(floor(vTexel));
    float text = glyphAt(t);
    float halo = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            halo = max(halo, glyphAt(t + ivec2(dx, dy)));
    float a = max(text, 0.85 * halo) * vOpacity;
    if (a <= 0.0)
        discard;
    fragColor = vec4(mix(vec3(0.03, 0.03, 0.04), uTextColor, text), a);
}
)";

}  // namespace shaders

}  // namespace fdp::render
