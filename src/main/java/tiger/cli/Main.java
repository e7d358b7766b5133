package tiger.cli;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import tiger.volume.VolumeException;

/** The {@code ./tiger} launcher's entry point: picks the subcommand and turns failures into one clear line. */
public final class Main {
    private static final List<Command> COMMANDS = List.of(
            new InfoCommand(),
            new SliceCommand(),
            new RenderCommand(),
            new ViewCommand(),
            new EditorCommand(),
            new PresetsCommand(),
            new BenchCommand(),
            new DemoCommand(),
            new ConvertCommand(),
            new GenerateLargeCommand());

    private Main() {}

    public static void main(String[] argv) {
        int code = run(argv);
        if (code != Command.KEEP_RUNNING) System.exit(code);
    }

    static int run(String[] argv) {
        Map<String, Command> byName = new LinkedHashMap<>();
        for (Command c : COMMANDS) byName.put(c.name(), c);
        String name = argv.length == 0 ? "help" : argv[0];
        if (name.equals("help") || name.equals("--help") || name.equals("-h")) {
            printHelp();
            return 0;
        }
        Command command = byName.get(name);
        if (command == null) {
            System.err.println("tiger: unknown command '" + name + "'");
            printHelp();
            return 2;
        }
        try {
            Args args = new Args(Arrays.asList(argv).subList(1, argv.length));
            return command.run(args);
        } catch (IllegalArgumentException e) { // a UsageException, or a value a model class refused
            System.err.println("tiger " + name + ": " + e.getMessage());
            System.err.println("usage: ./tiger " + command.usage());
            return 2;
        } catch (VolumeException | java.io.IOException e) {
            System.err.println("tiger " + name + ": " + e.getMessage());
            return 1;
        } catch (Exception e) {
            System.err.println("tiger " + name + ": " + e);
            if (Boolean.getBoolean("tiger.trace")) e.printStackTrace();
            return 1;
        }
    }

    private static void printHelp() {
        System.out.println("Tiger DVR: GPU direct volume rendering. Commands:");
        System.out.println("  ./tiger help");
        System.out.println("  ./tiger test            run every test (EGL/GLES headless, then desktop GL under Xvfb)");
        System.out.println("  ./tiger fuzz            a bounded fuzzing run of the volume header parsers (60 s each)");
        System.out.println("  ./tiger long-tests      the long stress cases");
        System.out.println(
                "  ./tiger mutation        mutation testing (PIT) of the GL-free code; report in target/pit-reports");
        for (Command c : COMMANDS) System.out.println("  ./tiger " + c.usage());
        System.out.println();
        System.out.println(VolumeArgs.HELP);
    }
}
