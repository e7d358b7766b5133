package tiger.bench;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.io.IOException;
import java.nio.file.Path;
import java.text.DecimalFormat;
import java.util.List;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.axis.LogarithmicAxis;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.Plot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.category.BoxAndWhiskerRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.statistics.DefaultBoxAndWhiskerCategoryDataset;
import org.jfree.data.xy.XYDataItem;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The benchmark's three kinds of plot in one style, so that a person reads them at a glance: white background,
 * a title, axis labels with units, a legend, the same colour for the same series across a figure.
 */
final class Charts {
    private static final int WIDTH = 900, HEIGHT = 540;
    private static final Color[] PALETTE = {
        new Color(0x1f77b4), new Color(0xff7f0e), new Color(0x2ca02c), new Color(0xd62728),
        new Color(0x9467bd), new Color(0x8c564b), new Color(0xe377c2), new Color(0x7f7f7f)
    };
    private static final BasicStroke DASHED =
            new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {6, 4}, 0);

    private Charts() {}

    /**
     * Box plots by category (boxes: quartiles and median; whiskers: the furthest values within 1.5 IQR; circles
     * beyond: outliers), one colour per series.
     */
    static JFreeChart boxPlot(
            String title, String categoryLabel, String valueLabel, DefaultBoxAndWhiskerCategoryDataset data) {
        JFreeChart chart = ChartFactory.createBoxAndWhiskerChart(title, categoryLabel, valueLabel, data, true);
        CategoryPlot plot = chart.getCategoryPlot();
        BoxAndWhiskerRenderer renderer = (BoxAndWhiskerRenderer) plot.getRenderer();
        renderer.setMeanVisible(false);
        renderer.setFillBox(true);
        renderer.setMaximumBarWidth(0.1);
        for (int s = 0; s < data.getRowCount(); s++) renderer.setSeriesPaint(s, colour(s));
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        return styled(chart, plot);
    }

    /** Bars by category, one colour per series. */
    static JFreeChart bars(String title, String categoryLabel, String valueLabel, DefaultCategoryDataset data) {
        JFreeChart chart = ChartFactory.createBarChart(title, categoryLabel, valueLabel, data);
        CategoryPlot plot = chart.getCategoryPlot();
        for (int s = 0; s < data.getRowCount(); s++) plot.getRenderer().setSeriesPaint(s, colour(s));
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        return styled(chart, plot);
    }

    /**
     * Measured series on log-log axes, points joined, and power-law fits as dashed lines, each fit in the colour of
     * the measured series whose name its own name starts with.
     */
    static JFreeChart scaling(
            String title, String xLabel, String yLabel, XYSeriesCollection measured, XYSeriesCollection fits) {
        XYPlot plot = logLogPlot(xLabel, yLabel);
        plot.setDataset(0, measured);
        plot.setRenderer(0, coloured(new XYLineAndShapeRenderer(true, true), measured.getSeriesCount()));
        plot.setDataset(1, fits);
        XYLineAndShapeRenderer dashed = new XYLineAndShapeRenderer(true, false);
        for (int f = 0; f < fits.getSeriesCount(); f++) {
            String name = fits.getSeriesKey(f).toString();
            for (int m = 0; m < measured.getSeriesCount(); m++) {
                if (name.startsWith(measured.getSeriesKey(m).toString())) dashed.setSeriesPaint(f, colour(m));
            }
            dashed.setSeriesStroke(f, DASHED);
        }
        plot.setRenderer(1, dashed);
        return styled(new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, plot, true), plot);
    }

    /**
     * Configurations as points of cost against error on log-log axes, one colour per series, and their Pareto
     * front as a black line whose points carry {@code frontLabels} (an empty label draws none).
     */
    static JFreeChart pareto(
            String title,
            String xLabel,
            String yLabel,
            XYSeriesCollection points,
            XYSeries front,
            List<String> frontLabels) {
        XYPlot plot = logLogPlot(xLabel, yLabel);
        plot.setDataset(0, new XYSeriesCollection(front));
        XYLineAndShapeRenderer line = new XYLineAndShapeRenderer(true, false);
        line.setSeriesPaint(0, Color.BLACK);
        plot.setRenderer(0, line);
        plot.setDataset(1, points);
        plot.setRenderer(1, coloured(new XYLineAndShapeRenderer(false, true), points.getSeriesCount()));
        Font small = new Font(Font.SANS_SERIF, Font.PLAIN, 10);
        for (int i = 0; i < front.getItemCount(); i++) {
            if (frontLabels.get(i).isEmpty()) continue;
            XYDataItem item = front.getDataItem(i);
            XYTextAnnotation label =
                    new XYTextAnnotation("  " + frontLabels.get(i), item.getXValue(), item.getYValue());
            label.setFont(small);
            label.setTextAnchor(TextAnchor.BOTTOM_LEFT);
            plot.addAnnotation(label);
        }
        return styled(new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, plot, true), plot);
    }

    static void save(JFreeChart chart, Path file) throws IOException {
        ChartUtils.saveChartAsPNG(file.toFile(), chart, WIDTH, HEIGHT);
    }

    private static XYPlot logLogPlot(String xLabel, String yLabel) {
        XYPlot plot = new XYPlot();
        plot.setDomainAxis(logAxis(xLabel));
        plot.setRangeAxis(logAxis(yLabel));
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        return plot;
    }

    /** Ticks at 1, 2, …, 9 times powers of ten, labelled in plain numbers. */
    private static LogarithmicAxis logAxis(String label) {
        LogarithmicAxis axis = new LogarithmicAxis(label);
        axis.setStrictValuesFlag(false);
        axis.setAutoRangeNextLogFlag(false);
        axis.setNumberFormatOverride(new DecimalFormat("#,##0.###"));
        return axis;
    }

    private static XYLineAndShapeRenderer coloured(XYLineAndShapeRenderer renderer, int series) {
        for (int s = 0; s < series; s++) renderer.setSeriesPaint(s, colour(s));
        return renderer;
    }

    private static Color colour(int series) {
        return PALETTE[series % PALETTE.length];
    }

    private static JFreeChart styled(JFreeChart chart, Plot plot) {
        chart.setBackgroundPaint(Color.WHITE);
        plot.setBackgroundPaint(Color.WHITE);
        return chart;
    }
}
