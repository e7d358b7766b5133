package tiger.core;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3ES3;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.ShortBuffer;
import java.util.List;

/**
 * Indexed triangles of {@link Vertex}es, uploaded once into a vertex array (attribute 0: position,
 * attribute 1: texture coordinates) on the first {@link #draw}.
 */
public final class Geometry implements GLResource {
    /** Corner order of {@link #box}: bit 0 is +x, bit 1 is +y, bit 2 is +z. */
    private static final short[] BOX_FACES = {
        1, 3, 7, 1, 7, 5, // +x
        0, 4, 6, 0, 6, 2, // -x
        2, 6, 7, 2, 7, 3, // +y
        0, 1, 5, 0, 5, 4, // -y
        4, 5, 7, 4, 7, 6, // +z
        0, 2, 3, 0, 3, 1, // -z
    };

    private final List<Vertex> vertices;
    private final short[] indices;
    private int vao, vbo, ibo;

    /**
     * Triangles over {@code vertices}, uploaded on the first draw.
     * @param vertices the vertices
     * @param indices three vertex indices per triangle, each checked against the vertex count
     */
    public Geometry(List<Vertex> vertices, short[] indices) {
        for (short i : indices) {
            if (i < 0 || i >= vertices.size())
                throw new IllegalArgumentException("index " + i + " outside " + vertices.size() + " vertices");
        }
        this.vertices = List.copyOf(vertices);
        this.indices = indices.clone();
    }

    /**
     * The box {@code [-hx,hx]×[-hy,hy]×[-hz,hz]} with texture coordinates 0..1 at its corners, faces wound
     * counter-clockwise seen from outside. Half-sizes of a volume's physical shape keep it from being stretched.
     * @param hx half-size along x
     * @param hy half-size along y
     * @param hz half-size along z
     * @return the box
     */
    public static Geometry box(float hx, float hy, float hz) {
        Vertex[] v = new Vertex[8];
        for (int c = 0; c < 8; c++) {
            int sx = c & 1, sy = (c >> 1) & 1, sz = (c >> 2) & 1;
            v[c] = new Vertex((2 * sx - 1) * hx, (2 * sy - 1) * hy, (2 * sz - 1) * hz).setTextureCoords(sx, sy, sz);
        }
        return new Geometry(List.of(v), BOX_FACES);
    }

    /** {@return the unit cube {@code [-1,1]³}} */
    public static Geometry unitCube() {
        return box(1, 1, 1);
    }

    /** {@return one triangle covering the viewport in clip space, texture coordinates 0..1 over the viewport} */
    public static Geometry fullScreenTriangle() {
        return new Geometry(
                List.of(
                        new Vertex(-1, -1, 0).setTextureCoords(0, 0, 0),
                        new Vertex(3, -1, 0).setTextureCoords(2, 0, 0),
                        new Vertex(-1, 3, 0).setTextureCoords(0, 2, 0)),
                new short[] {0, 1, 2});
    }

    /**
     * Draws the triangles, uploading them first if needed.
     * @param gl the context's GL, current on this thread
     */
    public void draw(GL3ES3 gl) {
        if (vao == 0) upload(gl);
        gl.glBindVertexArray(vao);
        gl.glDrawElements(GL.GL_TRIANGLES, indices.length, GL.GL_UNSIGNED_SHORT, 0);
        gl.glBindVertexArray(0);
    }

    private void upload(GL3ES3 gl) {
        FloatBuffer data = ByteBuffer.allocateDirect(vertices.size() * 6 * 4)
                .order(ByteOrder.nativeOrder())
                .asFloatBuffer();
        for (Vertex v : vertices)
            data.put(v.x()).put(v.y()).put(v.z()).put(v.s()).put(v.t()).put(v.r());
        data.flip();
        ShortBuffer idx = ByteBuffer.allocateDirect(indices.length * 2)
                .order(ByteOrder.nativeOrder())
                .asShortBuffer();
        idx.put(indices).flip();
        GLObjectCounter counter = GLObjectCounter.of(gl);
        int[] ids = new int[2];
        gl.glGenVertexArrays(1, ids, 0);
        vao = ids[0];
        counter.created(GLObjectCounter.Kind.VERTEX_ARRAY);
        gl.glGenBuffers(2, ids, 0);
        vbo = ids[0];
        ibo = ids[1];
        counter.created(GLObjectCounter.Kind.BUFFER);
        counter.created(GLObjectCounter.Kind.BUFFER);
        gl.glBindVertexArray(vao);
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo);
        gl.glBufferData(GL.GL_ARRAY_BUFFER, data.capacity() * 4L, data, GL.GL_STATIC_DRAW);
        gl.glEnableVertexAttribArray(0);
        gl.glVertexAttribPointer(0, 3, GL.GL_FLOAT, false, 24, 0);
        gl.glEnableVertexAttribArray(1);
        gl.glVertexAttribPointer(1, 3, GL.GL_FLOAT, false, 24, 12);
        gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, ibo);
        gl.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, idx.capacity() * 2L, idx, GL.GL_STATIC_DRAW);
        gl.glBindVertexArray(0);
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
        GLErrors.check(gl, "geometry upload");
    }

    @Override
    public void dispose(GL3ES3 gl) {
        if (vao == 0) return;
        GLObjectCounter counter = GLObjectCounter.of(gl);
        gl.glDeleteVertexArrays(1, new int[] {vao}, 0);
        gl.glDeleteBuffers(2, new int[] {vbo, ibo}, 0);
        counter.deleted(GLObjectCounter.Kind.VERTEX_ARRAY);
        counter.deleted(GLObjectCounter.Kind.BUFFER);
        counter.deleted(GLObjectCounter.Kind.BUFFER);
        vao = vbo = ibo = 0;
    }
}
