package tiger.volume.zarr;

import java.util.regex.Pattern;
import tiger.volume.VolumeException;

/**
 * The keys a store resolves: relative, {@code /}-separated, each segment of letters, digits, {@code . _ -} and
 * neither {@code .} nor {@code ..}. Keys come from metadata (a dataset's path) that the store itself supplied, so
 * they are checked before any store resolves them: no key names anything outside its store, and none carries a
 * URL's query, fragment, scheme or escape.
 */
public final class StoreKey {
    private static final Pattern SEGMENT = Pattern.compile("[A-Za-z0-9._-]{1,255}");
    private static final int MAX_LENGTH = 1024;

    private StoreKey() {}

    /**
     * Checks {@code key}.
     * @param location the store's location, for the message
     * @param key the key
     * @return the key
     * @throws VolumeException naming the store and key when it is refused
     */
    public static String check(String location, String key) throws VolumeException {
        if (key.isEmpty() || key.length() > MAX_LENGTH)
            throw refused(location, key, "empty or longer than " + MAX_LENGTH);
        if (key.startsWith("/")) throw refused(location, key, "absolute");
        for (String segment : key.split("/", -1)) {
            if (segment.equals(".") || segment.equals("..")) throw refused(location, key, "it climbs out of the store");
            if (!SEGMENT.matcher(segment).matches()) {
                throw refused(
                        location,
                        key,
                        "segment '" + segment + "' is empty or holds characters other than"
                                + " letters, digits, '.', '_' and '-'");
            }
        }
        return key;
    }

    /**
     * {@return {@code prefix/name}, or {@code name} for the root prefix ""}
     * @param prefix an array's or group's key prefix, "" for the store's root
     * @param name the key below it
     */
    static String join(String prefix, String name) {
        return prefix.isEmpty() ? name : prefix + "/" + name;
    }

    private static VolumeException refused(String location, String key, String why) {
        return new VolumeException(location, "key '" + key + "' refused: " + why, null);
    }
}
