package tiger.cli;

import tiger.bench.Benchmark;

/** {@code ./tiger bench}: the benchmark harness, which parses its own options. */
final class BenchCommand implements Command {
    @Override
    public String name() {
        return "bench";
    }

    @Override
    public String usage() {
        return "bench [--quick] [--out DIR] [--study NAME]   benchmarks: CSV, Markdown report and plots";
    }

    @Override
    public int run(Args args) {
        return Benchmark.run(args.words().toArray(new String[0]));
    }
}
