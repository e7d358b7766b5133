package tiger.tf;

import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import com.google.gson.JsonPrimitive;
import java.util.ArrayList;
import java.util.List;
import tiger.math.Rgba;

/**
 * The sidecar's JSON: what was edited, so that a TF reopens exactly. Numbers are written in their shortest exact
 * decimal form, so doubles round-trip bit for bit. Layout, with colours as {@code [r, g, b, a]}, straight, in [0, 1]:
 * <pre>
 * { "format": "tiger-dvr transfer function", "version": 1, "kind": "1d",
 *   "points": [ { "position": 0.5, "rgba": [1, 0, 0, 0.5] }, … ] }
 * { "format": "tiger-dvr transfer function", "version": 1, "kind": "2d",
 *   "widgets": [ { "shape": "rectangle", "left": …, "bottom": …, "right": …, "top": …, "rgba": […], "softness": … },
 *                { "shape": "triangle", "apex": …, "width": …, "height": …, "rgba": […], "softness": … } ] }
 * </pre>
 */
final class TransferFunctionJson {
    static final String FORMAT = "tiger-dvr transfer function";
    static final int VERSION = 1;

    private TransferFunctionJson() {}

    /** The JSON of an editable TF. */
    static String write(TransferFunction1D tf) {
        JsonObject root = header("1d");
        JsonArray points = new JsonArray();
        for (ControlPoint p : tf.points()) {
            JsonObject point = new JsonObject();
            point.addProperty("position", p.position());
            point.add("rgba", rgba(p.colour()));
            points.add(point);
        }
        root.add("points", points);
        return toText(root);
    }

    static String write(TransferFunction2D tf) {
        JsonObject root = header("2d");
        JsonArray widgets = new JsonArray();
        for (Widget w : tf.widgets()) widgets.add(widget(w));
        root.add("widgets", widgets);
        return toText(root);
    }

    /**
     * Parses a sidecar.
     *
     * @throws IllegalArgumentException naming the field, if the text is not a sidecar of a version this reads
     */
    static TransferFunction read(String json) {
        JsonObject root;
        try {
            root = object(JsonParser.parseString(json), "the sidecar");
        } catch (JsonParseException e) {
            throw new IllegalArgumentException("not JSON: " + e.getMessage(), e);
        }
        if (!FORMAT.equals(string(root, "format", "the sidecar"))) {
            throw new IllegalArgumentException("\"format\" is not \"" + FORMAT + "\"");
        }
        int version = (int) number(root, "version", "the sidecar");
        if (version != VERSION) throw new IllegalArgumentException("version " + version + " is not " + VERSION);
        String kind = string(root, "kind", "the sidecar");
        switch (kind) {
            case "1d":
                return readPoints(array(root, "points", "the sidecar"));
            case "2d":
                return readWidgets(array(root, "widgets", "the sidecar"));
            default:
                throw new IllegalArgumentException("\"kind\" is \"" + kind + "\", not \"1d\" or \"2d\"");
        }
    }

    private static JsonObject header(String kind) {
        JsonObject root = new JsonObject();
        root.addProperty("format", FORMAT);
        root.addProperty("version", VERSION);
        root.addProperty("kind", kind);
        return root;
    }

    private static String toText(JsonObject root) {
        return new GsonBuilder().setPrettyPrinting().create().toJson(root) + "\n";
    }

    private static JsonObject widget(Widget w) {
        JsonObject o = new JsonObject();
        if (w instanceof RectangleWidget r) {
            o.addProperty("shape", "rectangle");
            o.addProperty("left", r.left());
            o.addProperty("bottom", r.bottom());
            o.addProperty("right", r.right());
            o.addProperty("top", r.top());
        } else if (w instanceof TriangleWidget t) {
            o.addProperty("shape", "triangle");
            o.addProperty("apex", t.apex());
            o.addProperty("width", t.width());
            o.addProperty("height", t.height());
        }
        o.add("rgba", rgba(w.colour()));
        o.addProperty("softness", w.softness());
        return o;
    }

    private static JsonArray rgba(Rgba c) {
        JsonArray a = new JsonArray();
        a.add(c.r());
        a.add(c.g());
        a.add(c.b());
        a.add(c.a());
        return a;
    }

    private static TransferFunction1D readPoints(JsonArray array) {
        List<ControlPoint> points = new ArrayList<>();
        for (int i = 0; i < array.size(); i++) {
            String where = "points[" + i + "]";
            JsonObject o = object(array.get(i), where);
            points.add(new ControlPoint(number(o, "position", where), readRgba(o, where)));
        }
        return new TransferFunction1D(points);
    }

    private static TransferFunction2D readWidgets(JsonArray array) {
        List<Widget> widgets = new ArrayList<>();
        for (int i = 0; i < array.size(); i++) {
            String where = "widgets[" + i + "]";
            JsonObject o = object(array.get(i), where);
            Rgba colour = readRgba(o, where);
            double softness = number(o, "softness", where);
            String shape = string(o, "shape", where);
            switch (shape) {
                case "rectangle":
                    widgets.add(new RectangleWidget(
                            number(o, "left", where),
                            number(o, "bottom", where),
                            number(o, "right", where),
                            number(o, "top", where),
                            colour,
                            softness));
                    break;
                case "triangle":
                    widgets.add(new TriangleWidget(
                            number(o, "apex", where),
                            number(o, "width", where),
                            number(o, "height", where),
                            colour,
                            softness));
                    break;
                default:
                    throw new IllegalArgumentException(
                            where + ": \"shape\" is \"" + shape + "\", not \"rectangle\" or \"triangle\"");
            }
        }
        return new TransferFunction2D(widgets);
    }

    private static Rgba readRgba(JsonObject o, String where) {
        JsonArray a = array(o, "rgba", where);
        if (a.size() != 4) throw new IllegalArgumentException(where + ": \"rgba\" needs 4 numbers, has " + a.size());
        double[] c = new double[4];
        for (int i = 0; i < 4; i++) c[i] = numberValue(a.get(i), where + ".rgba[" + i + "]");
        return new Rgba(c[0], c[1], c[2], c[3]);
    }

    private static JsonObject object(JsonElement e, String where) {
        if (e == null || !e.isJsonObject()) throw new IllegalArgumentException(where + " must be a JSON object");
        return e.getAsJsonObject();
    }

    private static JsonArray array(JsonObject o, String name, String where) {
        JsonElement e = o.get(name);
        if (e == null || !e.isJsonArray())
            throw new IllegalArgumentException(where + ": \"" + name + "\" must be an array");
        return e.getAsJsonArray();
    }

    private static String string(JsonObject o, String name, String where) {
        JsonElement e = o.get(name);
        if (!(e instanceof JsonPrimitive p) || !p.isString()) {
            throw new IllegalArgumentException(where + ": \"" + name + "\" must be a string");
        }
        return p.getAsString();
    }

    private static double number(JsonObject o, String name, String where) {
        return numberValue(o.get(name), where + ": \"" + name + "\"");
    }

    private static double numberValue(JsonElement e, String what) {
        if (!(e instanceof JsonPrimitive p) || !p.isNumber())
            throw new IllegalArgumentException(what + " must be a number");
        return p.getAsDouble();
    }
}
