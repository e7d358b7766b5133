package tiger.ui;

import javax.swing.JComboBox;
import tiger.render.Classification;
import tiger.render.CompositingMode;
import tiger.render.RenderSettings;

/**
 * The viewer's choice of classification, midpoint or pre-integrated. Pre-integration is defined only for
 * front-to-back and back-to-front with a 1D TF, unshaded and without jitter ({@link RenderSettings}); with other
 * settings the chooser is disabled, shows the midpoint rule that renders, and says in its tooltip which control
 * stands in the way. The user's pick comes back once the settings allow it again. EDT only.
 *
 * @serial exclude
 */
final class ClassificationChooser extends JComboBox<Classification> {
    private static final long serialVersionUID = 1L;
    private static final String TIP = "midpoint: one TF sample in the middle of each step; pre-integrated: each step's"
            + " colour and opacity integrated between the samples at its two ends (a 1D TF, unshaded)";

    private Classification chosen = Classification.MIDPOINT;
    /** True while this class sets the selection itself, so that it is not taken for the user's pick. */
    private boolean showing;

    /** @param changed called when the user picks another classification */
    ClassificationChooser(Runnable changed) {
        super(Classification.values());
        setName("classification");
        setRenderer(new LabelRenderer<>(
                Classification.class, c -> c == Classification.PREINTEGRATED ? "pre-integrated" : "midpoint"));
        setToolTipText(TIP);
        addActionListener(e -> {
            if (showing) return;
            chosen = (Classification) getSelectedItem();
            changed.run();
        });
    }

    /**
     * Enables the chooser where {@code s} allows pre-integration and disables it, with the reason, where not.
     * @param s the settings the other controls ask for, with the midpoint rule
     * @return the classification to render {@code s} with: the user's pick where it applies, else the midpoint rule
     */
    Classification choose(RenderSettings s) {
        String why = whyNot(s);
        Classification c = why == null ? chosen : Classification.MIDPOINT;
        // every TF drag event comes here: touch the combo box only where something changed, as each touch repaints it
        if (isEnabled() != (why == null)) setEnabled(why == null);
        String tip = why == null ? TIP : why;
        if (!tip.equals(getToolTipText())) setToolTipText(tip);
        if (getSelectedItem() != c) {
            showing = true;
            try {
                setSelectedItem(c);
            } finally {
                showing = false;
            }
        }
        return c;
    }

    /**
     * {@return why {@code s} cannot be pre-integrated, in the viewer's words, or null when it can}
     * @param s the settings, with the midpoint rule
     */
    static String whyNot(RenderSettings s) {
        CompositingMode m = s.mode();
        if (m != CompositingMode.FRONT_TO_BACK && m != CompositingMode.BACK_TO_FRONT)
            return "pre-integration applies to the front-to-back and back-to-front schemes, not " + m.label();
        if (s.transferFunction1D() == null)
            return "pre-integration needs a 1D transfer function; this one uses the gradient magnitude";
        if (s.shading() != null) return "pre-integration integrates unshaded samples: turn Shading off";
        if (s.jitter()) return "pre-integration samples each step at its two ends: turn Jitter off";
        return null;
    }
}
