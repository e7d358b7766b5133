package tiger.render;

import java.util.ArrayList;
import java.util.List;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.volume.PatientDirection;

/**
 * The orientation cube of a 3D view of an oriented volume: a cube in the display frame of docs/rendering.md section 7
 * whose faces carry the patient direction they face (A on the anterior face, L on the left, ...), seen from the
 * view's direction and projected orthographically onto the screen's right and up. A small overlay in a corner, it
 * turns as the camera does; projected along the view, perspective would only distort it.
 */
public final class OrientationCube {
    private static final Vec3[] NORMALS = {
        new Vec3(1, 0, 0),
        new Vec3(-1, 0, 0),
        new Vec3(0, 1, 0),
        new Vec3(0, -1, 0),
        new Vec3(0, 0, 1),
        new Vec3(0, 0, -1)
    };

    private OrientationCube() {}

    /**
     * One face of the cube as seen on screen.
     *
     * @param label the patient direction the face's outward normal points to
     * @param normal the outward normal in the display frame
     * @param corners the face's four corners, in order around it, in screen units of the cube's half-edge: x to the
     *     screen's right, y up, z towards the eye
     * @param facing the cosine between the normal and the direction towards the eye, in (0, 1]: 1 face on
     */
    public record Face(String label, Vec3 normal, List<Vec3> corners, double facing) {
        /** {@return the centre of the face on screen, where its label goes} */
        public Vec3 centre() {
            Vec3 sum = Vec3.ZERO;
            for (Vec3 c : corners) sum = sum.plus(c);
            return sum.times(1.0 / corners.size());
        }
    }

    /**
     * {@return the faces of the cube of half-edge 1 that turn towards the eye of {@code camera} (one to three), each
     * projected onto the screen; they do not overlap}
     * @param camera the view's camera
     */
    public static List<Face> visibleFaces(Camera camera) {
        Vec3 right = camera.right(),
                up = camera.up(),
                towardsEye = camera.forward().times(-1);
        List<Face> faces = new ArrayList<>();
        for (Vec3 n : NORMALS) {
            double facing = n.dot(towardsEye);
            if (!(facing > 1e-9)) continue; // edge-on or turned away
            // two edges of the face, u × v = n, so the corners run counterclockwise seen from outside
            Vec3 u = new Vec3(n.y(), n.z(), n.x()), v = n.cross(u);
            List<Vec3> corners = new ArrayList<>(4);
            for (double[] s : new double[][] {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
                Vec3 p = n.plus(u.times(s[0])).plus(v.times(s[1]));
                corners.add(new Vec3(p.dot(right), p.dot(up), p.dot(towardsEye)));
            }
            faces.add(new Face(PatientDirection.of(PatientDirection.rasOfDisplay(n)), n, List.copyOf(corners), facing));
        }
        return List.copyOf(faces);
    }
}
