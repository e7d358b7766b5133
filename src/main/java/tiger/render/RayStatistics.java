package tiger.render;

/** Totals over a frame's rays, read back from the ray caster's statistics target. */
public record RayStatistics(long samples, long leaps) {}
