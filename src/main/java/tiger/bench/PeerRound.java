package tiger.bench;

import java.util.List;

/**
 * One round of the peer study on one scene: the median frame times of Tiger DVR at its equal-error step and of
 * VTK's two mappers at the study's step, their ratios, and whether the round meets issue 13's goal (Tiger DVR at
 * equal or lower error at least {@value #FIXED_GOAL}× faster than the fixed-point CPU mapper and
 * {@value #GPU_GOAL}× faster than the GPU mapper).
 *
 * @param scene      the scene's title
 * @param round      the round, from 1
 * @param order      the order the renderers ran in, e.g. {@code Tiger, GPU, fixed}
 * @param tigerStep  Tiger DVR's step in voxels
 * @param equalError whether that step's error is within the fixed-point mapper's (else it is the finest step tried)
 * @param tigerMs    Tiger DVR's median frame time
 * @param gpuMs      VTK's GPU mapper's median frame time
 * @param fixedMs    VTK's fixed-point mapper's median frame time
 */
record PeerRound(
        String scene,
        int round,
        String order,
        double tigerStep,
        boolean equalError,
        double tigerMs,
        double gpuMs,
        double fixedMs) {
    static final double FIXED_GOAL = 2, GPU_GOAL = 4;

    /** How many times faster Tiger DVR is than the fixed-point mapper. */
    double fixedRatio() {
        return fixedMs / tigerMs;
    }

    /** How many times faster Tiger DVR is than the GPU mapper. */
    double gpuRatio() {
        return gpuMs / tigerMs;
    }

    boolean meetsGoal() {
        return equalError && fixedRatio() >= FIXED_GOAL && gpuRatio() >= GPU_GOAL;
    }

    /** A row per round: times, ratios and the goal's outcome. */
    static Table table(List<PeerRound> rounds) {
        Table table = new Table(
                "scene",
                "round",
                "order",
                "Tiger step",
                "Tiger ms",
                "VTK GPU ms",
                "VTK fixed ms",
                "fixed ÷ Tiger",
                "GPU ÷ Tiger",
                "goal met");
        for (PeerRound r : rounds) {
            table.row(
                    r.scene,
                    r.round,
                    r.order,
                    r.tigerStep + (r.equalError ? "" : " (above the fixed mapper's error)"),
                    Formats.fixed(r.tigerMs, 1),
                    Formats.fixed(r.gpuMs, 1),
                    Formats.fixed(r.fixedMs, 1),
                    Formats.fixed(r.fixedRatio(), 2),
                    Formats.fixed(r.gpuRatio(), 2),
                    r.meetsGoal() ? "yes" : "no");
        }
        return table;
    }

    /** The rounds that miss the goal, one phrase each, e.g. {@code engine TF 1 round 2 (fixed 1.31×, GPU 4.20×)}. */
    static List<String> shortfalls(List<PeerRound> rounds) {
        return rounds.stream()
                .filter(r -> !r.meetsGoal())
                .map(r -> r.scene + " round " + r.round + " (fixed " + Formats.fixed(r.fixedRatio(), 2) + "×, GPU "
                        + Formats.fixed(r.gpuRatio(), 2) + "×" + (r.equalError ? "" : ", not at equal error") + ")")
                .toList();
    }
}
