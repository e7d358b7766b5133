package tiger.render;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import tiger.volume.brick.BrickKey;

/**
 * Which brick each slot of an atlas holds, and where a brick a frame needs goes: a free slot, else the slot of a
 * brick the frame does not need. Bricks of the pinned level (the coarsest, every sample's fallback) are never
 * evicted. GL-free; the caller uploads and keeps the page table in step with {@link #place}.
 */
final class BrickResidency {
    private final BrickKey[] slots;
    private final Map<BrickKey, Integer> resident = new HashMap<>();
    private final int pinnedLevel;
    private Deque<Integer> reusable = new ArrayDeque<>();

    BrickResidency(int capacity, int pinnedLevel) {
        slots = new BrickKey[capacity];
        this.pinnedLevel = pinnedLevel;
    }

    /** Starts a frame that needs {@code needed}: the slots free or holding bricks outside it become reusable. */
    void beginFrame(List<BrickKey> needed) {
        Set<BrickKey> wanted = new HashSet<>(needed);
        reusable = new ArrayDeque<>();
        for (int s = 0; s < slots.length; s++) {
            BrickKey k = slots[s];
            if (k == null) reusable.addFirst(s); // free slots first
            else if (k.level() != pinnedLevel && !wanted.contains(k)) reusable.addLast(s);
        }
    }

    /** {@return whether {@code key} is resident} */
    boolean isResident(BrickKey key) {
        return resident.containsKey(key);
    }

    /**
     * Gives {@code key} a slot, evicting the brick there: the slot, and the brick it held or null.
     * @throws IllegalStateException when no slot is reusable this frame
     */
    Placement place(BrickKey key) {
        Integer s = reusable.pollFirst();
        if (s == null)
            throw new IllegalStateException("no slot is free for " + key + ": the selection exceeds the atlas");
        BrickKey old = slots[s];
        if (old != null) resident.remove(old);
        slots[s] = key;
        resident.put(key, s);
        return new Placement(s, old);
    }

    /** Where a brick went and what it displaced. */
    record Placement(int slot, BrickKey evicted) {}

    /** {@return the number of resident bricks} */
    int residentCount() {
        return resident.size();
    }

    /** {@return the number of slots} */
    int capacity() {
        return slots.length;
    }
}
