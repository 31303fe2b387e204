package org.mobiface.emulator.gl;

/**
 * What an {@link OffscreenRenderer} actually runs on, as the driver reports it.
 *
 * @param vendor {@code GL_VENDOR}
 * @param renderer {@code GL_RENDERER}, e.g. {@code llvmpipe (LLVM 15.0.6, 256 bits)}
 * @param version {@code GL_VERSION}, e.g. {@code OpenGL ES-CM 1.1 Mesa 22.3.6}
 * @param profile JOGL's profile name, e.g. {@code GLES1}, {@code GLES3}
 * @param nativeEs whether the context is a native OpenGL ES one (not desktop GL)
 * @param emulatedFixedFunction whether fixed function runs through JOGL's shader emulation
 * @param samples multisample count of the framebuffer, 0 without multisampling
 * @param pipeline the renderer's {@link FaceRenderer#pipeline()}
 */
public record GlInfo(
        String vendor,
        String renderer,
        String version,
        String profile,
        boolean nativeEs,
        boolean emulatedFixedFunction,
        int samples,
        String pipeline) {

    /**
     * The context in a few words, for a summary line: {@code GLES1, native ES} or {@code GLES2,
     * desktop GL, fixed function emulated}.
     */
    public String context() {
        return profile
                + (nativeEs ? ", native ES" : ", desktop GL")
                + (emulatedFixedFunction ? ", fixed function emulated" : "");
    }

    /**
     * What was chosen: {@code GLES1 (native ES), 4x MSAA; <pipeline>}, with the emulation of fixed
     * function named when JOGL provides it.
     */
    public String capabilities() {
        return profile
                + (nativeEs ? " (native ES)" : " (desktop GL)")
                + (emulatedFixedFunction ? ", fixed function emulated by JOGL" : "")
                + ", "
                + (samples > 0 ? samples + "x MSAA" : "no MSAA")
                + "; "
                + pipeline;
    }

    /** What {@code --gl-info} prints: vendor, renderer, version and capabilities, a line each. */
    public java.util.List<String> lines() {
        return java.util.Arrays.asList(
                "GL vendor: " + vendor,
                "GL renderer: " + renderer,
                "GL version: " + version,
                "GL capabilities: profile " + capabilities());
    }

    /** One line for logs and benchmark notes: the capabilities, version, renderer and vendor. */
    @Override
    public String toString() {
        return capabilities() + ", " + version + ", " + renderer + " by " + vendor;
    }
}
