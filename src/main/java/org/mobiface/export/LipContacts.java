package org.mobiface.export;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.speech.TimedLabel;

/**
 * Counts how often a performance meets the two lip contacts a viewer checks, measured on a real
 * face at every video frame (time k/fps on the audio clock):
 *
 * <ul>
 *   <li><b>closure</b>: a frame inside a b, m, p or em phone whose inner lips are at most {@link
 *       #CLOSED_OPEN} MNS0 apart ({@link org.mobiface.core.mpeg4.MouthMetrics#open});
 *   <li><b>contact</b>: a frame inside an f or v phone where some vertex of the lower lip ({@link
 *       #lowerLip}) is within {@link #CONTACT_METRES} of the upper incisors' edge (9.10).
 * </ul>
 *
 * A phone counts when it holds at least one frame; it is <i>met</i> when all its frames are, and
 * <i>reached</i> when at least one is. The face is probed at its feature points through {@link
 * MouthOfModel}, so the figures are the blended geometry, not the weights. Not thread-safe.
 */
public final class LipContacts {
    /** Closed lips: inner-lip distance over MNS0 at most this. */
    public static final double CLOSED_OPEN = 0.05;

    /** Lower lip on the upper teeth: a lower-lip vertex within this many metres of 9.10. */
    public static final double CONTACT_METRES = 0.001;

    /** Frame and phone counts of one kind of contact. Immutable. */
    public static final class Count {
        public final int frames;
        public final int framesMet;
        public final int phones;
        public final int phonesMet;
        public final int phonesReached;

        /** The worst frame: the largest opening (closures) or distance in metres (contacts). */
        public final double worst;

        Count(int frames, int framesMet, int phones, int phonesMet, int reached, double worst) {
            this.frames = frames;
            this.framesMet = framesMet;
            this.phones = phones;
            this.phonesMet = phonesMet;
            this.phonesReached = reached;
            this.worst = worst;
        }

        /** Share of frames met, 1 when there are none. */
        public double frameShare() {
            return frames == 0 ? 1 : framesMet / (double) frames;
        }

        @Override
        public String toString() {
            return String.format(
                    Locale.ROOT,
                    "%d/%d frames (%.1f %%), %d/%d phones met at every frame, %d reached",
                    framesMet,
                    frames,
                    100 * frameShare(),
                    phonesMet,
                    phones,
                    phonesReached);
        }
    }

    public final Count closures;
    public final Count contacts;

    private LipContacts(Count closures, Count contacts) {
        this.closures = closures;
        this.contacts = contacts;
    }

    /** Whether a phone closes the lips (b, m, p, em; ARPAbet, any case, stress digits ignored). */
    public static boolean bilabial(String phone) {
        String p = bare(phone);
        return p.equals("b") || p.equals("m") || p.equals("p") || p.equals("em");
    }

    /** Whether a phone sets the lower lip on the upper teeth (f, v). */
    public static boolean labiodental(String phone) {
        String p = bare(phone);
        return p.equals("f") || p.equals("v");
    }

    private static String bare(String phone) {
        String p = phone.toLowerCase(Locale.ROOT);
        int end = p.length();
        while (end > 0 && Character.isDigit(p.charAt(end - 1))) {
            end--;
        }
        return p.substring(0, end);
    }

    /**
     * The lower lip's vertices: those of the {@code skin} part within 15 mm of 2.3 at rest that the
     * target dropping 2.3 the most (the widest-open viseme) lowers by at least half as much as 2.3,
     * which is the lower lip's outer and inner surface and none of the upper lip.
     */
    public static int[] lowerLip(MorphMesh model) {
        int lip = model.featurePoints().get("2.3").vertex();
        float[] base = model.base().positionsView();
        float[] drop = new float[base.length / 3];
        float most = 0;
        for (MorphTarget t : model.targets()) {
            int k = Arrays.binarySearch(t.verticesView(), lip);
            float d = k >= 0 ? -t.positionDeltasView()[3 * k + 1] : 0;
            if (d > most) {
                most = d;
                Arrays.fill(drop, 0f);
                int[] v = t.verticesView();
                float[] delta = t.positionDeltasView();
                for (int i = 0; i < v.length; i++) {
                    drop[v[i]] = -delta[3 * i + 1];
                }
            }
        }
        Set<Integer> skin = new TreeSet<>();
        for (MeshPart p : model.base().parts()) {
            if (p.name().equals("skin")) {
                for (int i = 0; i < p.indexCount(); i++) {
                    skin.add(p.index(i));
                }
            }
        }
        List<Integer> out = new ArrayList<>();
        for (int v : skin) {
            double dx = base[3 * v] - base[3 * lip];
            double dy = base[3 * v + 1] - base[3 * lip + 1];
            double dz = base[3 * v + 2] - base[3 * lip + 2];
            if (dx * dx + dy * dy + dz * dz < 0.015 * 0.015 && drop[v] >= 0.5 * most) {
                out.add(v);
            }
        }
        int[] a = new int[out.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = out.get(i);
        }
        return a;
    }

    /**
     * Measures a performance on a model that has the feature points 2.2, 2.3, 8.3, 8.4 and 9.10
     * (the default head at any level).
     */
    public static LipContacts measure(Performance p, MorphMesh model, int fps) {
        MouthOfModel mouth = new MouthOfModel(model, lowerLip(model), "9.10");
        FaceAnimation anim = p.animation();
        float[] w = new float[anim.targetCount()];
        double rate = p.utterance().sampleRate();
        int[] closure = new int[6];
        int[] contact = new int[6];
        double[] worst = {0, 0};
        for (TimedLabel phone : p.utterance().phones()) {
            boolean b = bilabial(phone.label());
            if (!b && !labiodental(phone.label())) {
                continue;
            }
            int[] c = b ? closure : contact;
            int first = (int) Math.ceil(phone.start() / rate * fps);
            int frames = 0;
            int met = 0;
            for (int k = first; k / (double) fps * rate < phone.end(); k++) {
                anim.evaluate(Performance.frameTime(k, fps), w);
                mouth.pose(anim.targetNames(), w);
                double value = b ? mouth.open() : mouth.nearest("9.10");
                boolean ok = b ? value <= CLOSED_OPEN : value <= CONTACT_METRES;
                worst[b ? 0 : 1] = Math.max(worst[b ? 0 : 1], value);
                frames++;
                met += ok ? 1 : 0;
            }
            if (frames > 0) {
                c[0] += frames;
                c[1] += met;
                c[2]++;
                c[3] += met == frames ? 1 : 0;
                c[4] += met > 0 ? 1 : 0;
            }
        }
        return new LipContacts(
                new Count(closure[0], closure[1], closure[2], closure[3], closure[4], worst[0]),
                new Count(contact[0], contact[1], contact[2], contact[3], contact[4], worst[1]));
    }
}
