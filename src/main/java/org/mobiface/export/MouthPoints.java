package org.mobiface.export;

import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

/**
 * The five points of a face the timeline's mouth metrics read (2.2 and 2.3, the inner lip
 * midpoints; 8.3 and 8.4, the lip corners; 9.15, the nose's tip for MNS0), as a model of their own:
 * their neutral positions, every target's deltas at them and the five feature points, all floats as
 * they are in the face. {@link MouthOfModel} on it computes exactly what it computes on the whole
 * face (the same terms, added in the same order), so a command that only measures the mouth need
 * not build or load the whole head: {@code mobiface timeline} keeps the default head's points in a
 * small file made on first use ({@link #write}, {@link #read}) instead of generating the
 * 10,000-vertex head in every process.
 *
 * <p>Stateless and thread-safe.
 */
public final class MouthPoints {
    /** The feature points kept, in this order. */
    static final String[] POINTS = {"2.2", "2.3", "8.3", "8.4", "9.15"};

    private static final int MAGIC = 0x4d465054; // "MFPT"

    /** Bounds for reading a file back: a cache is never trusted. */
    private static final int MAX_TARGETS = 1024;

    private static final int MAX_NAME = 1024;

    private MouthPoints() {}

    /**
     * The points of {@code face}.
     *
     * @throws IllegalArgumentException if the face lacks one of the feature points
     */
    public static MorphMesh of(MorphMesh face) {
        int[] original = new int[POINTS.length];
        for (int p = 0; p < POINTS.length; p++) {
            FeaturePoint fp = face.featurePoints().get(POINTS[p]);
            if (fp == null) {
                throw new IllegalArgumentException("model has no feature point " + POINTS[p]);
            }
            original[p] = fp.vertex();
        }
        int[] kept = Arrays.stream(original).distinct().sorted().toArray();
        int n = kept.length;
        float[] pos = new float[3 * n];
        float[] nrm = new float[3 * n];
        float[] uv = new float[2 * n];
        float[] fp = face.base().positionsView();
        float[] fn = face.base().normalsView();
        float[] fuv = face.base().texCoordsView();
        for (int i = 0; i < n; i++) {
            System.arraycopy(fp, 3 * kept[i], pos, 3 * i, 3);
            System.arraycopy(fn, 3 * kept[i], nrm, 3 * i, 3);
            System.arraycopy(fuv, 2 * kept[i], uv, 2 * i, 2);
        }
        List<MorphTarget> targets = new ArrayList<>();
        for (MorphTarget t : face.targets()) {
            int[] v = t.verticesView();
            List<Integer> entries = new ArrayList<>();
            for (int j = 0; j < v.length; j++) {
                if (Arrays.binarySearch(kept, v[j]) >= 0) {
                    entries.add(j);
                }
            }
            int[] nv = new int[entries.size()];
            float[] pd = new float[3 * nv.length];
            float[] nd = new float[3 * nv.length];
            for (int e = 0; e < nv.length; e++) {
                int j = entries.get(e);
                nv[e] = Arrays.binarySearch(kept, v[j]);
                System.arraycopy(t.positionDeltasView(), 3 * j, pd, 3 * e, 3);
                System.arraycopy(t.normalDeltasView(), 3 * j, nd, 3 * e, 3);
            }
            targets.add(new MorphTarget(t.name(), nv, pd, nd));
        }
        List<FeaturePoint> points = new ArrayList<>();
        for (int p = 0; p < POINTS.length; p++) {
            points.add(new FeaturePoint(POINTS[p], Arrays.binarySearch(kept, original[p])));
        }
        Mesh base = new Mesh(pos, nrm, uv, new ArrayList<>(), new ArrayList<>(), new ArrayList<>());
        return new MorphMesh(base, targets, points);
    }

    /**
     * Writes points made by {@link #of} with a key saying what they were made from (for the default
     * head: the build that generated it), floats bit for bit.
     */
    public static void write(MorphMesh points, String key, OutputStream out) throws IOException {
        DataOutputStream d = new DataOutputStream(out);
        d.writeInt(MAGIC);
        d.writeUTF(key);
        Mesh base = points.base();
        d.writeInt(base.vertexCount());
        floats(d, base.positionsView());
        floats(d, base.normalsView());
        floats(d, base.texCoordsView());
        d.writeInt(points.targets().size());
        for (MorphTarget t : points.targets()) {
            d.writeUTF(t.name());
            d.writeInt(t.size());
            for (int v : t.verticesView()) {
                d.writeInt(v);
            }
            floats(d, t.positionDeltasView());
            floats(d, t.normalDeltasView());
        }
        for (String id : POINTS) {
            d.writeInt(points.featurePoints().get(id).vertex());
        }
        d.flush();
    }

    /**
     * Reads what {@link #write} wrote with the same key; null for another key or a file that is not
     * such points (truncated, corrupt, an older layout): the caller makes them afresh.
     */
    public static MorphMesh read(InputStream in, String key) {
        try {
            DataInputStream d = new DataInputStream(in);
            if (d.readInt() != MAGIC || !d.readUTF().equals(key)) {
                return null;
            }
            int n = d.readInt();
            if (n < 1 || n > POINTS.length) {
                return null;
            }
            float[] pos = floats(d, 3 * n);
            float[] nrm = floats(d, 3 * n);
            float[] uv = floats(d, 2 * n);
            int count = d.readInt();
            if (count < 0 || count > MAX_TARGETS) {
                return null;
            }
            List<MorphTarget> targets = new ArrayList<>();
            for (int t = 0; t < count; t++) {
                String name = d.readUTF();
                int size = d.readInt();
                if (name.length() > MAX_NAME || size < 0 || size > n) {
                    return null;
                }
                int[] v = new int[size];
                for (int i = 0; i < size; i++) {
                    v[i] = d.readInt();
                    if (v[i] < 0 || v[i] >= n) {
                        return null;
                    }
                }
                targets.add(new MorphTarget(name, v, floats(d, 3 * size), floats(d, 3 * size)));
            }
            List<FeaturePoint> points = new ArrayList<>();
            for (String id : POINTS) {
                int v = d.readInt();
                if (v < 0 || v >= n) {
                    return null;
                }
                points.add(new FeaturePoint(id, v));
            }
            if (d.read() != -1) {
                return null;
            }
            Mesh base =
                    new Mesh(pos, nrm, uv, new ArrayList<>(), new ArrayList<>(), new ArrayList<>());
            return new MorphMesh(base, targets, points);
        } catch (IOException | RuntimeException e) {
            return null; // not our file: make the points again
        }
    }

    private static void floats(DataOutputStream d, float[] values) throws IOException {
        for (float f : values) {
            d.writeInt(Float.floatToRawIntBits(f));
        }
    }

    private static float[] floats(DataInputStream d, int count) throws IOException {
        float[] out = new float[count];
        for (int i = 0; i < count; i++) {
            out[i] = Float.intBitsToFloat(d.readInt());
        }
        return out;
    }
}
