package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * A face model: the neutral mesh M0, named relative morph targets over it, and the MPEG-4 feature
 * points placed on it. Target names follow DESIGN.md ({@code viseme1}..{@code viseme16}, the six
 * emotions, {@code blink}, ...). Immutable and thread-safe.
 */
public final class MorphMesh {
    private final Mesh base;
    private final List<MorphTarget> targets;
    private final Map<String, Integer> targetIndex;
    private final Map<String, FeaturePoint> featurePoints;
    private final float[] headBounds; // null unless withHeadBounds gave them

    public MorphMesh(Mesh base, List<MorphTarget> targets, List<FeaturePoint> featurePoints) {
        this(base, targets, featurePoints, null);
    }

    private MorphMesh(
            Mesh base,
            List<MorphTarget> targets,
            List<FeaturePoint> featurePoints,
            float[] headBounds) {
        this.headBounds = headBounds == null ? null : headBounds.clone();
        this.base = Objects.requireNonNull(base, "base");
        this.targets = Collections.unmodifiableList(new ArrayList<>(targets));
        Map<String, Integer> idx = new LinkedHashMap<>();
        int n = base.vertexCount();
        for (int i = 0; i < targets.size(); i++) {
            MorphTarget t = targets.get(i);
            if (idx.put(t.name(), i) != null) {
                throw new IllegalArgumentException("duplicate target " + t.name());
            }
            int[] v = t.verticesView();
            if (v.length > 0 && v[v.length - 1] >= n) {
                throw new IllegalArgumentException(
                        "target " + t.name() + " moves vertex " + v[v.length - 1] + " of " + n);
            }
        }
        Map<String, FeaturePoint> fp = new LinkedHashMap<>();
        for (FeaturePoint p : featurePoints) {
            if (p.vertex() >= n) {
                throw new IllegalArgumentException(
                        "feature point " + p.id() + " on vertex " + p.vertex() + " of " + n);
            }
            fp.put(p.id(), p);
        }
        this.targetIndex = Collections.unmodifiableMap(idx);
        this.featurePoints = Collections.unmodifiableMap(fp);
    }

    /** The neutral mesh M0. */
    public Mesh base() {
        return base;
    }

    public List<MorphTarget> targets() {
        return targets;
    }

    /** Index of the named target in {@link #targets()}, or -1. */
    public int targetIndex(String name) {
        Integer i = targetIndex.get(name);
        return i == null ? -1 : i;
    }

    public MorphTarget target(String name) {
        int i = targetIndex(name);
        return i < 0 ? null : targets.get(i);
    }

    /** Feature points by MPEG-4 id, in insertion order. */
    public Map<String, FeaturePoint> featurePoints() {
        return featurePoints;
    }

    /**
     * The same model with the bounds of its head as the file tells them (a skinned avatar's
     * vertices on its head joint), {minX, minY, minZ, maxX, maxY, maxZ}.
     */
    public MorphMesh withHeadBounds(float[] bounds) {
        if (bounds.length != 6) {
            throw new IllegalArgumentException("bounds need 6 values");
        }
        return new MorphMesh(base, targets, new ArrayList<>(featurePoints.values()), bounds);
    }

    /**
     * The same model with every material double-sided, or every one single-sided ({@link
     * Material#doubleSided()}): to draw a model the way a format without the flag would, or to
     * compare the two looks.
     */
    public MorphMesh withDoubleSided(boolean doubleSided) {
        List<Material> materials = new ArrayList<>();
        for (Material m : base.materials().values()) {
            materials.add(m.withDoubleSided(doubleSided));
        }
        Mesh sided =
                new Mesh(
                        base.positionsView(),
                        base.normalsView(),
                        base.texCoordsView(),
                        base.parts(),
                        materials,
                        new ArrayList<>(base.textures().values()));
        return new MorphMesh(sided, targets, new ArrayList<>(featurePoints.values()), headBounds);
    }

    /** The head's bounds the file gave ({@link #withHeadBounds}), or null if unknown. */
    public float[] headBounds() {
        return headBounds == null ? null : headBounds.clone();
    }
}
