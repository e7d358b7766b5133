package tiger.bench;

import tiger.render.RenderSettings;
import tiger.render.VolumeRenderer;

/**
 * One configuration under test: a renderer and the settings it renders with; the camera comes from the orbit.
 * Arms of one comparison may share a renderer (schemes) or not (texture formats, skipping on and off).
 *
 * @param label names the arm in tables and legends
 */
public record Arm(String label, VolumeRenderer renderer, RenderSettings settings) {}
