package org.mobiface.core.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class MidletHostTest {
    private static final class Recorder implements Midlet {
        final List<String> calls = new ArrayList<>();

        @Override
        public void startApp() {
            calls.add("start");
        }

        @Override
        public void pauseApp() {
            calls.add("pause");
        }

        @Override
        public void destroyApp(boolean unconditional) {
            calls.add("destroy");
        }
    }

    @Test
    void followsMidpStatesAndCallsStartAppOnResume() {
        Recorder app = new Recorder();
        MidletHost host = new MidletHost(app);
        assertEquals(MidletHost.State.LOADED, host.state());
        host.start();
        host.togglePause();
        assertEquals(MidletHost.State.PAUSED, host.state());
        host.togglePause();
        assertEquals(MidletHost.State.ACTIVE, host.state());
        host.destroy();
        host.destroy();
        assertEquals(List.of("start", "pause", "start", "destroy"), app.calls);
    }

    @Test
    void refusesTransitionsThatMakeNoSense() {
        MidletHost host = new MidletHost(new Recorder());
        assertThrows(IllegalStateException.class, host::resume);
        assertThrows(IllegalStateException.class, host::pause);
        host.start();
        assertThrows(IllegalStateException.class, host::start);
        host.destroy();
        assertThrows(IllegalStateException.class, host::resume);
    }
}
