package tiger.cli;

/** One {@code ./tiger} subcommand. */
interface Command {
    /** What {@link #run} returns when it opened a window: the process lives until the window closes. */
    int KEEP_RUNNING = -1;

    String name();

    /** One line for {@code ./tiger help}. */
    String usage();

    /** Runs the command; returns the process exit code. */
    int run(Args args) throws Exception;
}
