package org.mobiface.android;

import android.app.Activity;
import android.opengl.GLSurfaceView;
import android.os.Bundle;
import android.view.View;
import android.widget.Button;
import android.widget.EditText;
import android.widget.LinearLayout;
import android.widget.TextView;
import java.io.IOException;
import java.io.InputStream;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.app.AudioClock;
import org.mobiface.core.app.MidletHost;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.script.Emotion;
import org.mobiface.emulator.DeviceProfile;

/**
 * The talking head on Android: the second host of the core's application (the desktop emulator is
 * the first). The Activity owns what a host owns, as MIDP's application manager does on a phone:
 * the lifecycle ({@code onResume} starts or resumes the {@link MidletHost}, {@code onPause} pauses
 * it, {@code onDestroy} destroys it), the GL surface and its loop ({@link FaceSurfaceRenderer}),
 * and the clock: each spoken take plays on an {@link AudioTrackLine}, whose playback head is the
 * animation's time, so pause, resume and replay act on the track.
 *
 * <p>Input: a text field and Speak (or the intent extra {@link #EXTRA_TEXT}, spoken on start), six
 * emotion buttons (the desktop's keys 1 to 6) and Replay. The model is the level of the default
 * head that the handset profile's budgets pick, read from the APK's assets.
 *
 * <p>Threads: UI thread for the lifecycle and buttons, GLSurfaceView's thread for frames, one
 * synthesis thread; the talking head is thread-safe for exactly that.
 */
public class TalkingHeadActivity extends Activity {
    /** Text (or tagged markup) to speak when the activity starts. */
    public static final String EXTRA_TEXT = "org.mobiface.android.TEXT";

    /** The device profile among the assets: budgets, GL path, frame-rate cap. */
    static final String PROFILE_ASSET = "profile/handset.properties";

    private DeviceProfile device;
    private HandsetHead.Choice level;
    private TalkingHeadMidlet head;
    private MidletHost host;
    private GLSurfaceView surface;
    private FaceSurfaceRenderer renderer;
    private AndroidSpeech speech;
    private ExecutorService synthesis;
    private EditText text;
    private TextView status;
    private final Button[] emotionButtons = new Button[TalkingHeadMidlet.PREVIEW_KEYS.size()];
    private Button replayButton;

    @Override
    protected void onCreate(Bundle saved) {
        super.onCreate(saved);
        try {
            device = DeviceProfile.parse(PROFILE_ASSET, "handset", getAssets().open(PROFILE_ASSET));
            level = HandsetHead.choose(this::openAsset, device);
        } catch (IOException e) {
            throw new IllegalStateException("the APK's assets are incomplete: " + e, e);
        }
        speech = new AndroidSpeech();
        synthesis = Executors.newSingleThreadExecutor();
        head =
                new TalkingHeadMidlet(
                        speech.visemeSet(),
                        speech.options(),
                        u -> new AudioClock(new AudioTrackLine(u.sampleRate()), u));
        host = new MidletHost(head);
        renderer = new FaceSurfaceRenderer(level.model, head, device);

        surface = new GLSurfaceView(this);
        surface.setEGLContextClientVersion(renderer.glVersion());
        surface.setRenderer(renderer);
        setContentView(layout());

        String extra = getIntent() == null ? null : getIntent().getStringExtra(EXTRA_TEXT);
        if (extra != null && !extra.trim().isEmpty()) {
            text.setText(extra);
            speak(extra);
        }
    }

    private InputStream openAsset(String name) throws IOException {
        return getAssets().open(name);
    }

    private View layout() {
        LinearLayout root = new LinearLayout(this);
        root.setOrientation(LinearLayout.VERTICAL);
        root.addView(
                surface,
                new LinearLayout.LayoutParams(LinearLayout.LayoutParams.MATCH_PARENT, 0, 1f));
        status = new TextView(this);
        status.setText(level.level + " triangles, " + renderer.pipeline());
        root.addView(status);
        text = new EditText(this);
        text.setHint("Something to say");
        root.addView(text);

        LinearLayout actions = new LinearLayout(this);
        Button speak = new Button(this);
        speak.setText("Speak");
        speak.setOnClickListener(v -> speak(text.getText().toString()));
        actions.addView(speak);
        replayButton = new Button(this);
        replayButton.setText("Replay");
        replayButton.setOnClickListener(v -> head.replay());
        actions.addView(replayButton);
        root.addView(actions);

        LinearLayout emotions = new LinearLayout(this);
        for (int i = 0; i < emotionButtons.length; i++) {
            Emotion e = TalkingHeadMidlet.PREVIEW_KEYS.get(i);
            Button b = new Button(this);
            b.setText(e.targetName());
            b.setOnClickListener(v -> head.previewEmotion(e));
            emotionButtons[i] = b;
            emotions.addView(
                    b,
                    new LinearLayout.LayoutParams(0, LinearLayout.LayoutParams.WRAP_CONTENT, 1f));
        }
        root.addView(emotions);
        return root;
    }

    /** Parses, synthesises and queues the text on the synthesis thread. */
    Future<?> speak(String source) {
        return synthesis.submit(
                () -> {
                    try {
                        head.enqueue(speech.perform("text field", source));
                    } catch (InvalidInputException e) {
                        runOnUiThread(() -> text.setError(e.getMessage()));
                    }
                });
    }

    @Override
    protected void onResume() {
        super.onResume();
        if (host.state() == MidletHost.State.LOADED) {
            host.start();
        } else if (host.state() == MidletHost.State.PAUSED) {
            host.resume();
        }
        surface.onResume();
    }

    @Override
    protected void onPause() {
        surface.onPause();
        if (host.state() == MidletHost.State.ACTIVE) {
            host.pause();
        }
        super.onPause();
    }

    @Override
    protected void onDestroy() {
        host.destroy();
        synthesis.shutdownNow();
        speech.close();
        super.onDestroy();
    }

    // For the tests: what the host holds.

    MidletHost host() {
        return host;
    }

    TalkingHeadMidlet head() {
        return head;
    }

    FaceSurfaceRenderer renderer() {
        return renderer;
    }

    HandsetHead.Choice level() {
        return level;
    }

    DeviceProfile device() {
        return device;
    }

    Button emotionButton(Emotion e) {
        return emotionButtons[TalkingHeadMidlet.PREVIEW_KEYS.indexOf(e)];
    }

    Button replayButton() {
        return replayButton;
    }
}
