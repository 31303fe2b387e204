package org.mobiface.core.app;

/**
 * The application side of a MIDP-style lifecycle (javax.microedition.midlet.MIDlet's three
 * callbacks). The host calls them; the application never drives its own loop, clock or GL context.
 * {@code startApp} is called on the first start and again on every resume, as in MIDP.
 */
public interface Midlet {
    void startApp();

    void pauseApp();

    /**
     * @param unconditional true when the application may not refuse (always, here)
     */
    void destroyApp(boolean unconditional);
}
