package tiger.volume.zarr;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import com.google.gson.JsonPrimitive;
import java.math.BigDecimal;
import java.nio.charset.StandardCharsets;
import tiger.volume.VolumeException;

/**
 * Reads one metadata document of a store ({@code .zarray}, {@code .zattrs}) with every field checked: each
 * failure names the store, the key and the field, and says what was expected.
 */
final class MetadataJson {
    /** The most bytes a metadata document may hold: far above any real one, small enough to parse at once. */
    static final int MAX_BYTES = 1 << 20;

    private final String source;

    private MetadataJson(String source) {
        this.source = source;
    }

    /**
     * {@return the document {@code bytes} of {@code key}, parsed as a JSON object}
     * @param store where the key was read, for messages
     */
    static JsonObject parse(ZarrStore store, String key, byte[] bytes) throws VolumeException {
        try {
            JsonElement e = JsonParser.parseString(new String(bytes, StandardCharsets.UTF_8));
            if (!e.isJsonObject()) throw new VolumeException(where(store, key), "not a JSON object", null);
            return e.getAsJsonObject();
        } catch (JsonParseException e) {
            throw new VolumeException(where(store, key), "not valid JSON: " + e.getMessage(), e);
        }
    }

    /** {@return a checker whose messages name {@code key} of {@code store}} */
    static MetadataJson of(ZarrStore store, String key) {
        return new MetadataJson(where(store, key));
    }

    private static String where(ZarrStore store, String key) {
        return store.location() + " " + key;
    }

    /** {@return the failure of {@code field}: what was expected and what was found} */
    VolumeException bad(String field, String problem) {
        return new VolumeException(source, "field '" + field + "' " + problem, null);
    }

    /** {@return {@code o.name}, required} */
    JsonElement required(JsonObject o, String field, String name) {
        JsonElement e = o.get(name);
        if (e == null || e.isJsonNull()) throw bad(field, "is missing");
        return e;
    }

    /** {@return {@code e} as an array} */
    JsonArray array(JsonElement e, String field) {
        if (!e.isJsonArray()) throw bad(field, "must be an array, got " + e);
        return e.getAsJsonArray();
    }

    /** {@return {@code e} as an object} */
    JsonObject object(JsonElement e, String field) {
        if (!e.isJsonObject()) throw bad(field, "must be an object, got " + e);
        return e.getAsJsonObject();
    }

    /** {@return {@code e} as a string} */
    String string(JsonElement e, String field) {
        if (!e.isJsonPrimitive() || !e.getAsJsonPrimitive().isString()) throw bad(field, "must be a string, got " + e);
        return e.getAsString();
    }

    /** {@return {@code e} as an integer in {@code [lo, hi]}} */
    long integer(JsonElement e, String field, long lo, long hi) {
        BigDecimal d = number(e, field);
        if (d.stripTrailingZeros().scale() > 0) throw bad(field, "must be an integer, got " + e);
        if (d.compareTo(BigDecimal.valueOf(lo)) < 0 || d.compareTo(BigDecimal.valueOf(hi)) > 0) {
            throw bad(field, "must lie in [" + lo + ", " + hi + "], got " + e);
        }
        return d.longValueExact();
    }

    /** {@return {@code e} as a finite number, positive if asked} */
    double real(JsonElement e, String field, boolean positive) {
        double v = number(e, field).doubleValue();
        if (!Double.isFinite(v) || (positive && !(v > 0))) {
            throw bad(field, "must be a finite" + (positive ? " positive" : "") + " number, got " + e);
        }
        return v;
    }

    private BigDecimal number(JsonElement e, String field) {
        if (!e.isJsonPrimitive() || !((JsonPrimitive) e).isNumber()) throw bad(field, "must be a number, got " + e);
        try {
            return e.getAsBigDecimal();
        } catch (NumberFormatException x) {
            throw bad(field, "must be a number, got " + e);
        }
    }
}
