package org.mobiface.core.meshopt;

/**
 * Modes 1 ("triangles") and 2 ("indices") of {@code EXT_meshopt_compression}, written from the
 * specification (KhronosGroup/glTF, extensions/2.0/Vendor/EXT_meshopt_compression, Appendix A).
 *
 * <p>Triangles: a header {@code 0xe1}, one code byte per triangle, extra data, and a 16-byte table
 * ({@code codeaux}) at the end. The decoder keeps a 16-entry FIFO of recent edges and one of recent
 * vertices, the next unused index ({@code next}) and the last explicitly coded one ({@code last});
 * most triangles reuse an edge and add the next new vertex, one byte in all.
 *
 * <p>Indices: a header {@code 0xd1}, one LEB128 varint per index (bit 0 picks one of two running
 * baselines, the rest is a zigzag delta from it), and 4 reserved bytes.
 *
 * <p>Every read is checked against the data region, the data must be used up exactly, and an index
 * that does not fit the output's 16 or 32 bits is an error, so a truncated stream is an error and a
 * changed byte never reads outside the stream. Stateless and thread-safe.
 */
final class IndexCodec {
    static final int TRIANGLES_HEADER = 0xe1;
    static final int SEQUENCE_HEADER = 0xd1;

    private IndexCodec() {}

    /** The decoding state of one triangle stream: FIFOs, counters and the data cursor. */
    private static final class Triangles {
        final MeshoptStream s;
        final byte[] d;
        final int start;
        final int end; // start of codeaux: the data must stop here
        final int[] edges = new int[32];
        final int[] verts = new int[16];
        int edgeCount;
        int vertCount;
        int next;
        int last;
        int pos;

        Triangles(MeshoptStream s, int dataStart, int end) {
            this.s = s;
            this.d = s.data;
            this.start = s.offset;
            this.pos = dataStart;
            this.end = end;
        }

        int edgeA(int i) {
            return edges[(((edgeCount - 1 - i) & 15) << 1)];
        }

        int edgeB(int i) {
            return edges[(((edgeCount - 1 - i) & 15) << 1) + 1];
        }

        void pushEdge(int a, int b) {
            int e = (edgeCount & 15) << 1;
            edges[e] = a;
            edges[e + 1] = b;
            edgeCount++;
        }

        /** The vertex pushed {@code i} pushes ago (0 = the latest). */
        int vertex(int i) {
            return verts[(vertCount - 1 - i) & 15];
        }

        void pushVertex(int v) {
            verts[vertCount & 15] = v;
            vertCount++;
        }

        int dataByte() {
            if (pos >= end) {
                throw s.at(pos - start, "triangle data runs into the code table");
            }
            return d[pos++] & 0xFF;
        }

        /** An explicitly coded index: a zigzag varint delta from {@code last}. */
        int index() {
            long r = varint(s, pos, end, "triangle data runs into the code table");
            int v = (int) r;
            pos = (int) (r >>> 32);
            last += (v & 1) != 0 ? ~(v >>> 1) : (v >>> 1);
            return last;
        }
    }

    /**
     * An unsigned LEB128 value of at most 5 bytes starting at {@code at}, read before {@code
     * limit}: the value in the low 32 bits, the position after it in the high 32.
     */
    private static long varint(MeshoptStream s, int at, int limit, String past) {
        byte[] d = s.data;
        int v = 0;
        for (int k = 0; k < 5; k++) {
            if (at >= limit) {
                throw s.at(at - s.offset, past);
            }
            int b = d[at++] & 0xFF;
            v |= (b & 0x7F) << (7 * k);
            if (b < 0x80) {
                return (v & 0xFFFFFFFFL) | ((long) at << 32);
            }
        }
        throw s.at(at - s.offset - 5, "varint longer than 5 bytes");
    }

    /** Checks the stream is at least {@code min} bytes and starts with {@code header}. */
    private static void start(
            MeshoptStream s, int min, String tooShortFor, int header, String mode) {
        if (s.length < min) {
            throw s.whole(s.length + " bytes is too short for " + tooShortFor);
        }
        int h = s.data[s.offset] & 0xFF;
        if (h != header) {
            throw s.at(0, String.format("header 0x%02x, expected 0x%02x (%s)", h, header, mode));
        }
    }

    /**
     * Decodes {@code count} triangle-list indices into {@code out} as little-endian {@code
     * indexSize}-byte integers.
     */
    static void decodeTriangles(byte[] out, int count, int indexSize, MeshoptStream s) {
        if (count % 3 != 0) {
            throw s.whole(count + " indices are no whole number of triangles");
        }
        int triangles = count / 3;
        start(
                s,
                1 + triangles + 16,
                triangles + " triangles (header, a code byte each and a 16-byte table)",
                TRIANGLES_HEADER,
                "triangles");
        int start = s.offset;
        byte[] d = s.data;
        int aux = start + s.length - 16;
        if (d[aux + 14] != 0 || d[aux + 15] != 0) {
            throw s.at(aux + 14 - start, "the code table's last two bytes must be 0");
        }
        for (int i = 0; i < 14; i++) {
            int b = d[aux + i] & 0xFF;
            if ((b >>> 4) == 15 || (b & 15) == 15) {
                throw s.at(aux + i - start, "the code table holds a nibble 0xf");
            }
        }
        long limit = indexSize == 2 ? 0xFFFFL : 0xFFFFFFFFL;
        Triangles t = new Triangles(s, start + 1 + triangles, aux);
        for (int i = 0; i < triangles; i++) {
            int codeAt = start + 1 + i;
            int code = d[codeAt] & 0xFF;
            int hi = code >>> 4;
            int lo = code & 15;
            int a, b, c;
            if (hi < 15) {
                // A recent edge and a third vertex.
                a = t.edgeA(hi);
                b = t.edgeB(hi);
                if (lo == 0) {
                    c = t.next++;
                    t.pushVertex(c);
                } else if (lo < 13) {
                    c = t.vertex(lo);
                } else if (lo < 15) {
                    c = lo == 13 ? t.last - 1 : t.last + 1;
                    t.last = c;
                    t.pushVertex(c);
                } else {
                    c = t.index();
                    t.pushVertex(c);
                }
                t.pushEdge(c, b);
                t.pushEdge(a, c);
            } else {
                int z, w;
                boolean explicit = lo >= 14;
                if (!explicit) {
                    int x = d[aux + lo] & 0xFF;
                    z = x >>> 4;
                    w = x & 15;
                    a = t.next++;
                } else {
                    int x = t.dataByte();
                    if (x == 0) {
                        t.next = 0; // restart: concatenated independent streams
                    }
                    z = x >>> 4;
                    w = x & 15;
                    a = lo == 14 ? t.next++ : t.index();
                }
                b = z == 0 ? t.next++ : (z < 15 ? t.vertex(z - 1) : t.index());
                c = w == 0 ? t.next++ : (w < 15 ? t.vertex(w - 1) : t.index());
                t.pushEdge(b, a);
                t.pushEdge(c, b);
                t.pushEdge(a, c);
                t.pushVertex(a);
                if (z == 0 || z == 15) {
                    t.pushVertex(b);
                }
                if (w == 0 || w == 15) {
                    t.pushVertex(c);
                }
            }
            int o = 3 * i * indexSize;
            if ((a & 0xFFFFFFFFL) > limit
                    || (b & 0xFFFFFFFFL) > limit
                    || (c & 0xFFFFFFFFL) > limit) {
                throw s.at(
                        codeAt - start,
                        "triangle "
                                + i
                                + " decodes to an index beyond "
                                + (indexSize * 8)
                                + " bits");
            }
            put(out, o, a, indexSize);
            put(out, o + indexSize, b, indexSize);
            put(out, o + 2 * indexSize, c, indexSize);
        }
        if (t.pos != aux) {
            throw s.at(t.pos - start, (aux - t.pos) + " bytes of triangle data left unused");
        }
    }

    /** Decodes {@code count} indices of any topology (mode 2) into {@code out}. */
    static void decodeSequence(byte[] out, int count, int indexSize, MeshoptStream s) {
        start(
                s,
                1 + count + 4,
                count + " indices (header, at least a byte each and 4 tail bytes)",
                SEQUENCE_HEADER,
                "indices");
        int start = s.offset;
        int end = start + s.length - 4;
        long limit = indexSize == 2 ? 0xFFFFL : 0xFFFFFFFFL;
        int last0 = 0, last1 = 0;
        int pos = start + 1;
        for (int i = 0; i < count; i++) {
            int at = pos;
            long r = varint(s, pos, end, "index data runs into the tail");
            int v = (int) r;
            pos = (int) (r >>> 32);
            int delta = (v & 2) != 0 ? ~(v >>> 2) : (v >>> 2);
            int x;
            if ((v & 1) == 0) {
                x = last0 += delta;
            } else {
                x = last1 += delta;
            }
            if ((x & 0xFFFFFFFFL) > limit) {
                throw s.at(
                        at - start, "index " + i + " decodes beyond " + (indexSize * 8) + " bits");
            }
            put(out, i * indexSize, x, indexSize);
        }
        if (pos != end) {
            throw s.at(pos - start, (end - pos) + " bytes of index data left unused");
        }
    }

    private static void put(byte[] out, int o, int v, int size) {
        out[o] = (byte) v;
        out[o + 1] = (byte) (v >>> 8);
        if (size == 4) {
            out[o + 2] = (byte) (v >>> 16);
            out[o + 3] = (byte) (v >>> 24);
        }
    }
}
