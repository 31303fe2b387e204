package org.mobiface.android;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import android.content.Intent;
import java.util.List;
import org.junit.Test;
import org.junit.runner.RunWith;
import org.mobiface.core.app.MidletHost;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.script.Emotion;
import org.robolectric.Robolectric;
import org.robolectric.RobolectricTestRunner;
import org.robolectric.android.controller.ActivityController;
import org.robolectric.annotation.Config;

/** The Activity as the host of the core's lifecycle, its buttons, and its choice of model. */
@RunWith(RobolectricTestRunner.class)
@Config(sdk = 35)
public class TalkingHeadActivityTest {
    @Test
    public void lifecycleMapsOntoTheMidletHost() {
        ActivityController<TalkingHeadActivity> c =
                Robolectric.buildActivity(TalkingHeadActivity.class).create();
        MidletHost host = c.get().host();
        assertEquals(MidletHost.State.LOADED, host.state());
        c.start().resume();
        assertEquals("onResume starts", MidletHost.State.ACTIVE, host.state());
        c.pause();
        assertEquals("onPause pauses", MidletHost.State.PAUSED, host.state());
        c.resume();
        assertEquals("onResume resumes", MidletHost.State.ACTIVE, host.state());
        c.pause().stop().destroy();
        assertEquals("onDestroy destroys", MidletHost.State.DESTROYED, host.state());
    }

    @Test
    public void handsetProfilePicksThe922TriangleLevelFromTheAssets() throws Exception {
        TalkingHeadActivity a = Robolectric.buildActivity(TalkingHeadActivity.class).create().get();
        assertEquals(922, a.level().level);
        assertEquals(922, a.level().model.base().triangleCount());
        assertTrue(a.level().memoryBytes <= a.device().memoryBudget());
        assertEquals("the handset profile is the paper's ES 1.1 path", 1, a.renderer().glVersion());
        Measurements.write(
                "model.properties",
                "level.triangles="
                        + a.level().level
                        + "\nlevel.vertices="
                        + a.level().model.base().vertexCount()
                        + "\nlevel.targets="
                        + a.level().model.targets().size()
                        + "\nmodel.bytes="
                        + a.level().memoryBytes
                        + "\nbudget.bytes="
                        + a.device().memoryBudget()
                        + "\nbudget.triangles="
                        + a.device().triangleBudget()
                        + "\n");
    }

    @Test
    public void eachEmotionButtonRaisesItsEmotion() {
        ActivityController<TalkingHeadActivity> c =
                Robolectric.buildActivity(TalkingHeadActivity.class).create().start().resume();
        TalkingHeadMidlet head = c.get().head();
        List<String> targets = head.targetNames();
        float[] w = new float[head.targetCount()];
        for (Emotion e : TalkingHeadMidlet.PREVIEW_KEYS) {
            assertTrue(c.get().emotionButton(e).performClick());
            int k = targets.indexOf(e.targetName());
            Wait.until(
                    e + " rises",
                    () -> {
                        head.weightsAt(head.clock().seconds(), w);
                        return w[k] > 0.5f;
                    });
            for (Emotion other : TalkingHeadMidlet.PREVIEW_KEYS) {
                if (other != e) {
                    assertTrue(
                            other + " gives way to " + e,
                            w[targets.indexOf(other.targetName())] < w[k]);
                }
            }
        }
        c.pause().stop().destroy();
    }

    @Test
    public void intentTextIsSpokenAndReplayStartsItAgain() {
        Intent i = new Intent();
        i.putExtra(TalkingHeadActivity.EXTRA_TEXT, "Your message has been sent.");
        ActivityController<TalkingHeadActivity> c =
                Robolectric.buildActivity(TalkingHeadActivity.class, i).create().start().resume();
        TalkingHeadMidlet head = c.get().head();
        Wait.until(
                "the intent's text is synthesised and spoken",
                () -> {
                    head.clock().seconds(); // the render loop's read takes the queued take
                    return head.utterancesSpoken() == 1;
                });
        assertTrue(c.get().replayButton().performClick());
        assertEquals("replay is no new utterance", 1, head.utterancesSpoken());
        c.pause().stop().destroy();
    }
}
