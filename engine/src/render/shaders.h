#pragma once
// GLSL 330 core sources of freecut_render's two programs.

namespace freecut::engine::gl {

// Meshes: Blinn-Phong, one directional light, lit from both sides (open
// meshes and cut pieces seen from inside stay lit), output sRGB-encoded.
inline constexpr const char* kMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aColor;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProjection;
uniform mat4 uLightViewProjection;
out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;
out vec4 vLightClip;
void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vLightClip = uLightViewProjection * world;
    vNormal = uNormalMatrix * aNormal;
    vUv = aUv;
    vColor = aColor;
    gl_Position = uViewProjection * world;
}
)";

inline constexpr const char* kMeshFragmentShader = R"(#version 330 core
in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vColor;
in vec4 vLightClip;
uniform vec4 uBaseColor;
uniform bool uShadows;
uniform sampler2DShadow uShadowMap;
uniform float uShadowTexel;
uniform bool uHasTexture;
uniform sampler2D uTexture;
uniform float uShininess;
uniform float uOpacity;
uniform vec3 uToLight;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uSpecular;
uniform vec3 uEye;
out vec4 fragColor;
// 0 in shadow .. 1 lit: four taps of the hardware-filtered comparison (PCF);
// outside the shadow map's box everything is lit.
float lightVisibility() {
    if (!uShadows) return 1.0;
    vec3 p = 0.5 * vLightClip.xyz / vLightClip.w + 0.5;
    if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        vec2 offset = (vec2(i & 1, i >> 1) - 0.5) * uShadowTexel;
        sum += texture(uShadowMap, vec3(p.xy + offset, p.z));
    }
    return 0.25 * sum;
}
void main() {
    vec4 albedo = uBaseColor * vColor;
    if (uHasTexture) albedo *= texture(uTexture, vUv);
    vec3 n = length(vNormal) > 0.0 ? normalize(vNormal) : vec3(0.0);
    if (!gl_FrontFacing) n = -n;
    vec3 toEye = normalize(uEye - vWorldPosition);
    float diffuse = max(dot(n, uToLight), 0.0) * lightVisibility();
    float highlight = diffuse > 0.0 ? pow(max(dot(n, normalize(uToLight + toEye)), 0.0), uShininess) : 0.0;
    vec3 linear = albedo.rgb * (uAmbient + uLightColor * diffuse) + uLightColor * (uSpecular * highlight);
    fragColor = vec4(pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)), albedo.a * uOpacity);
}
)";

// Shadow map: depth only, from the light.
inline constexpr const char* kShadowVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uModel;
uniform mat4 uLightViewProjection;
void main() { gl_Position = uLightViewProjection * uModel * vec4(aPosition, 1.0); }
)";

inline constexpr const char* kShadowFragmentShader = R"(#version 330 core
void main() {}
)";

// Debug draw: world positions through the camera, or pixels (origin top-left)
// straight to clip space; round points.
inline constexpr const char* kDebugVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aSize;
uniform mat4 uViewProjection;
uniform bool uScreen;
uniform vec2 uViewport;
out vec4 vColor;
void main() {
    if (uScreen) {
        gl_Position = vec4(2.0 * aPosition.x / uViewport.x - 1.0, 1.0 - 2.0 * aPosition.y / uViewport.y, 0.0, 1.0);
    } else {
        gl_Position = uViewProjection * vec4(aPosition, 1.0);
    }
    gl_PointSize = aSize;
    vColor = aColor;
}
)";

inline constexpr const char* kDebugFragmentShader = R"(#version 330 core
in vec4 vColor;
uniform bool uRoundPoints;
out vec4 fragColor;
void main() {
    if (uRoundPoints) {
        vec2 c = 2.0 * gl_PointCoord - 1.0;
        if (dot(c, c) > 1.0) discard;
    }
    fragColor = vColor;
}
)";

}  // namespace freecut::engine::gl
