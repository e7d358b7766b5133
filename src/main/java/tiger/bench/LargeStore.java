package tiger.bench;

import java.nio.file.Path;

/**
 * What the large-volume study streams, and within which budgets: the store folder ({@code --store}, by default the
 * 64 GiB store {@code ./tiger generate-large} writes beside the repository), the host brick cache's budget ({@code
 * --host-budget}) and the GPU atlas's ({@code --gpu-budget}), by default issue 18's 4 GiB and 1 GiB.
 *
 * @param store the OME-Zarr store folder
 * @param hostBudgetBytes the bytes the host brick cache may hold
 * @param gpuBudgetBytes the bytes the GPU atlas may take
 */
public record LargeStore(Path store, long hostBudgetBytes, long gpuBudgetBytes) {
    /** Where the study looks for the store unless told: relative to the repository, as {@code ../shared} is. */
    public static final Path DEFAULT_STORE = Path.of("..", "large", "cells.ome.zarr");

    /** {@return the default store and issue 18's budgets, 4 GiB of host memory and 1 GiB of GPU memory} */
    public static LargeStore defaults() {
        return new LargeStore(DEFAULT_STORE, 4L << 30, 1L << 30);
    }

    /**
     * {@return these options with another store}
     *
     * @param folder the store folder
     */
    public LargeStore withStore(Path folder) {
        return new LargeStore(folder, hostBudgetBytes, gpuBudgetBytes);
    }

    /**
     * {@return these options with another host budget}
     *
     * @param bytes the bytes the host brick cache may hold
     */
    public LargeStore withHostBudget(long bytes) {
        return new LargeStore(store, bytes, gpuBudgetBytes);
    }

    /**
     * {@return these options with another GPU budget}
     *
     * @param bytes the bytes the GPU atlas may take
     */
    public LargeStore withGpuBudget(long bytes) {
        return new LargeStore(store, hostBudgetBytes, bytes);
    }
}
