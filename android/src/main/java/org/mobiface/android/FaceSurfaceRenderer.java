package org.mobiface.android;

import android.opengl.GLSurfaceView;
import android.util.Log;
import java.util.Collections;
import javax.microedition.khronos.egl.EGLConfig;
import javax.microedition.khronos.opengles.GL10;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.RenderLoop;
import org.mobiface.core.app.RiggedScene;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.emulator.DeviceProfile;

/**
 * GLSurfaceView's renderer: the host's side of the core's render loop. Each {@link #onDrawFrame} is
 * one {@link RenderLoop#tick()}: the talking head's clock (the audio track's playback head while it
 * speaks) gives the time, the head the animation weights, the binding maps them onto the model's
 * targets, and the ES 1.1 or ES 2.0 face renderer blends and draws; the loop then sleeps to stay
 * under the profile's frame-rate cap, as on the desktop.
 *
 * <p>GLSurfaceView calls it on its GL thread only; {@link #framesDrawn()} may be read anywhere.
 */
final class FaceSurfaceRenderer implements GLSurfaceView.Renderer {
    private final FaceFrameRenderer face;
    private final Es11FaceRenderer es11; // null on the ES 2.0 path
    private final RenderLoop loop;
    private int width = 1;
    private int height = 1;
    private volatile long frames;

    FaceSurfaceRenderer(MorphMesh model, TalkingHeadMidlet head, DeviceProfile device) {
        if (device.gl() == DeviceProfile.GlPath.ES2) {
            this.es11 = null;
            this.face = new Es20FaceRenderer(model);
        } else {
            this.es11 = new Es11FaceRenderer(model);
            this.face = es11;
        }
        // The core's scene for a host that draws a model: the head's weights bound to its targets.
        RiggedScene scene =
                new RiggedScene(
                        head,
                        Collections.singletonList(model),
                        0,
                        (level, m) -> {},
                        warning -> Log.w("mobiface", warning));
        this.loop = new RenderLoop(head.clock(), scene, this::render, device.fpsCap());
    }

    /** The GL client version the surface must be made with (GLSurfaceView's EGL context). */
    int glVersion() {
        return es11 == null ? 2 : 1;
    }

    String pipeline() {
        return face.pipeline();
    }

    /** The face renderer (tests drive it against a recording GL). */
    FaceFrameRenderer face() {
        return face;
    }

    @Override
    public void onSurfaceCreated(GL10 gl, EGLConfig config) {
        use(gl);
        face.init(); // a new surface is a new context: everything is uploaded again
    }

    @Override
    public void onSurfaceChanged(GL10 gl, int width, int height) {
        this.width = Math.max(1, width);
        this.height = Math.max(1, height);
    }

    @Override
    public void onDrawFrame(GL10 gl) {
        use(gl);
        try {
            loop.tick();
            frames++;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt(); // GLSurfaceView is stopping its thread
        }
    }

    private void use(GL10 gl) {
        if (es11 != null) {
            es11.use(gl);
        }
    }

    /** The loop's frame: the model's weights, blended and drawn. */
    private void render(float[] modelWeights, FrameTimings timings) {
        face.draw(modelWeights, width, height);
    }

    long framesDrawn() {
        return frames;
    }

    /** Animation time of the last frame drawn. */
    double lastTime() {
        return loop.lastTime();
    }
}
