package org.mobiface.core.mesh;

/**
 * Where a model's head is, so a camera can frame the face of any avatar, not only of a model that
 * is all head: a full-body avatar in its bind pose is mostly body, and framing its bounds leaves
 * the face a few pixels tall.
 *
 * <p>In order of trust: the head the file names ({@link MorphMesh#headBounds()}: the vertices a
 * skinned avatar weights to its head joint, found by the glTF reader from the VRM humanoid {@code
 * head} bone or a joint named {@code Head}, {@code head}, {@code J_Bip_C_Head}); else the region
 * the model's morph targets move (avatars keep their blend shapes on the face: lips, jaw, eyes,
 * brows), widened by {@link #FACE_MARGIN} of its size on every side so the whole face shows; else
 * the whole model. Stateless and thread-safe.
 */
public final class HeadBounds {
    /** Fraction of the moved region's size added on each side (forehead, chin, ears). */
    public static final float FACE_MARGIN = 0.35f;

    /** Where {@link #of} found the head. */
    public enum Source {
        /** The skinned head the file names. */
        HEAD_JOINT,
        /** The region the morph targets move. */
        FACE_TARGETS,
        /** The whole model (no targets, no head joint). */
        WHOLE_MODEL
    }

    private HeadBounds() {}

    /** {minX, minY, minZ, maxX, maxY, maxZ} of the head. */
    public static float[] of(MorphMesh model) {
        float[] b = model.headBounds();
        if (b != null) {
            return b;
        }
        b = moved(model);
        return b != null ? b : model.base().bounds();
    }

    public static Source source(MorphMesh model) {
        if (model.headBounds() != null) {
            return Source.HEAD_JOINT;
        }
        return moved(model) != null ? Source.FACE_TARGETS : Source.WHOLE_MODEL;
    }

    /** The widened bounds of the vertices any target moves, clipped to the model; or null. */
    private static float[] moved(MorphMesh model) {
        float[] p = model.base().positionsView();
        float[] b = {
            Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE,
            -Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE
        };
        boolean any = false;
        for (MorphTarget t : model.targets()) {
            int[] v = t.verticesView();
            for (int i = 0; i < v.length; i++) {
                for (int c = 0; c < 3; c++) {
                    float x = p[3 * v[i] + c];
                    b[c] = Math.min(b[c], x);
                    b[c + 3] = Math.max(b[c + 3], x);
                }
                any = true;
            }
        }
        if (!any) {
            return null;
        }
        float[] all = model.base().bounds();
        for (int c = 0; c < 3; c++) {
            float m = FACE_MARGIN * (b[c + 3] - b[c]);
            b[c] = Math.max(all[c], b[c] - m);
            b[c + 3] = Math.min(all[c + 3], b[c + 3] + m);
        }
        return b;
    }
}
