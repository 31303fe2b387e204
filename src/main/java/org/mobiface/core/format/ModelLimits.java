package org.mobiface.core.format;

/**
 * The sizes a model reader accepts before it allocates anything. A face for a handset has a few
 * thousand vertices and a desktop avatar a few hundred thousand; the limits leave a wide margin
 * above both while keeping a hostile file from asking for gigabytes. Constants only.
 */
public final class ModelLimits {
    /** Largest single model file (OBJ, MTL, glTF JSON, GLB or buffer) read into memory. */
    public static final long MAX_FILE_BYTES = 256L * 1024 * 1024;

    /**
     * Most vertices of the welded mesh (and most positions/texcoords/normals in one OBJ). Below
     * 2^21 so an OBJ corner's three indices pack into one long when welding.
     */
    public static final int MAX_VERTICES = 2_000_000;

    /** Most triangles over all parts. */
    public static final int MAX_TRIANGLES = 4_000_000;

    /** Most morph targets. */
    public static final int MAX_TARGETS = 1024;

    /** Most vertices in one OBJ face (larger polygons are refused, not triangulated). */
    public static final int MAX_FACE_CORNERS = 256;

    /** Most texture pixels (width x height), checked before decoding. */
    public static final long MAX_TEXTURE_PIXELS = 8192L * 8192;

    /** Longest texture side. */
    public static final int MAX_TEXTURE_SIDE = 16384;

    /** Most parts (OBJ usemtl groups, glTF primitives). */
    public static final int MAX_PARTS = 4096;

    /** Most feature points. */
    public static final int MAX_FEATURE_POINTS = 4096;

    private ModelLimits() {}
}
