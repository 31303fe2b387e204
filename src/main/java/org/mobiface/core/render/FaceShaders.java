package org.mobiface.core.render;

/**
 * The OpenGL ES 2.0 path's GLSL ES 1.00 shaders, shared by every host's ES 2.0 renderer (the
 * desktop's JOGL {@code Es2Renderer}, the Android app's): per-pixel Blinn-Phong lighting by {@link
 * LightRig}, the diffuse texture times the diffuse colour, two-sided lighting for open parts.
 * Attributes {@code aPosition}, {@code aNormal}, {@code aTexCoord}; the uniforms are named below.
 * Constants only; thread-safe.
 */
public final class FaceShaders {
    private FaceShaders() {}

    public static final String VERTEX =
            """
            #version 100
            attribute vec3 aPosition;
            attribute vec3 aNormal;
            attribute vec2 aTexCoord;
            uniform mat4 uModelView;
            uniform mat4 uProjection;
            uniform mat3 uNormalMatrix;
            varying vec3 vNormal;
            varying vec2 vTexCoord;
            void main() {
                vNormal = uNormalMatrix * aNormal;
                vTexCoord = aTexCoord;
                gl_Position = uProjection * (uModelView * vec4(aPosition, 1.0));
            }
            """;

    // The sum and clamp are LightRig's formula, per fragment; ES 1.x evaluates it per vertex.
    public static final String FRAGMENT =
            """
            #version 100
            #ifdef GL_FRAGMENT_PRECISION_HIGH
            precision highp float;
            #else
            precision mediump float;
            #endif
            uniform sampler2D uTexture;
            uniform vec4 uDiffuse;
            uniform vec3 uSpecular;
            uniform float uShininess;
            uniform vec3 uAmbient;
            uniform vec3 uLightDir[2];
            uniform vec3 uHalfVector[2];
            uniform vec3 uLightDiffuse[2];
            uniform vec3 uLightSpecular[2];
            uniform bool uTwoSided;
            varying vec3 vNormal;
            varying vec2 vTexCoord;
            void main() {
                vec3 n = normalize(vNormal);
                if (uTwoSided && !gl_FrontFacing) {
                    n = -n;
                }
                vec3 c = uAmbient * uDiffuse.rgb;
                for (int i = 0; i < 2; i++) {
                    float d = dot(n, uLightDir[i]);
                    if (d > 0.0) {
                        c += uLightDiffuse[i] * uDiffuse.rgb * d;
                        float h = max(dot(n, uHalfVector[i]), 0.0);
                        c += uLightSpecular[i] * uSpecular * pow(h, uShininess);
                    }
                }
                gl_FragColor = vec4(min(c, vec3(1.0)), uDiffuse.a) * texture2D(uTexture, vTexCoord);
            }
            """;
}
