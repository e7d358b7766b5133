package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.JButton;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import tiger.render.IsoSurface;

/** The iso scheme's surfaces panel without a display: Add fills the widest gap, four at most, one stays. */
class IsoSurfacePanelTest {
    @Test
    void addFillsTheWidestGapUpToFourAndRemoveKeepsOne() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            IsoSurfacePanel p = new IsoSurfacePanel();
            AtomicInteger edits = new AtomicInteger();
            p.addChangeListener(e -> edits.incrementAndGet());
            assertEquals(List.of(0.5), values(p));
            JButton add = button(p, "isoAdd"), remove = button(p, "isoRemove");
            assertFalse(remove.isEnabled(), "the only surface stays");
            add.doClick(); // gaps [0, 0.5] and [0.5, 1] tie: the first
            add.doClick(); // then [0.5, 1]
            add.doClick(); // then [0, 0.25], the first of four equal gaps
            assertEquals(List.of(0.5, 0.25, 0.75, 0.125), values(p));
            assertFalse(add.isEnabled(), IsoSurface.MAX_SURFACES + " at most");
            assertEquals(3, p.slider().selectedIndex(), "the new surface is selected");
            p.slider().select(1);
            remove.doClick();
            assertEquals(List.of(0.5, 0.75, 0.125), values(p));
            assertTrue(add.isEnabled());
            assertTrue(edits.get() >= 4, "each edit is an event");
        });
    }

    private static List<Double> values(IsoSurfacePanel p) {
        return p.isoSurfaces().stream().map(IsoSurface::value).toList();
    }

    /** The button called {@code name} in {@code root}, depth first. */
    private static JButton button(java.awt.Container root, String name) {
        for (java.awt.Component c : root.getComponents()) {
            if (c instanceof JButton b && name.equals(b.getName())) return b;
            if (c instanceof java.awt.Container inner) {
                JButton found = button(inner, name);
                if (found != null) return found;
            }
        }
        return null;
    }
}
