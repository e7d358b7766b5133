package tiger.volume.zarr;

import java.util.Optional;
import tiger.volume.VolumeException;

/**
 * A key-value store holding Zarr arrays: keys such as {@code 0/.zarray} or {@code 0/1.2.3}, values as bytes.
 * Implementations are thread-safe, so that a brick cache may read chunks from several threads at once.
 */
public interface ZarrStore {
    /** {@return where the store is (a folder or a URL), for messages} */
    String location();

    /**
     * Reads the value of {@code key}, never more than {@code maxBytes} of it.
     * @param key a key checked by {@link StoreKey#check}
     * @param maxBytes the most bytes the value may hold: what the metadata promises
     * @return the value, or empty when the store has no such key (an unwritten chunk, read as the fill value)
     * @throws VolumeException naming the store and key: a refused key, a value longer than {@code maxBytes}, or a
     *         store that failed (after its retries, for a remote one)
     */
    Optional<byte[]> read(String key, int maxBytes) throws VolumeException;
}
