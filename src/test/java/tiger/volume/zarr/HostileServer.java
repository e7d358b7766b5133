package tiger.volume.zarr;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * An HTTP server on 127.0.0.1 for the tests: it serves a folder, except for the keys given a hostile behaviour, and
 * counts the requests per key; public for the CLI's tests of a URL. Closing it interrupts handlers that are still stalling.
 */
public final class HostileServer implements AutoCloseable {
    /** What the server does for one request. */
    interface Behaviour {
        void answer(HttpExchange exchange, int requestNumber) throws IOException, InterruptedException;
    }

    private final HttpServer server;
    private final ExecutorService threads = Executors.newCachedThreadPool(r -> {
        Thread t = new Thread(r, "hostile-server");
        t.setDaemon(true);
        return t;
    });
    private final Map<String, Behaviour> behaviours = new ConcurrentHashMap<>();
    private final Map<String, AtomicInteger> requests = new ConcurrentHashMap<>();

    /** Serves {@code folder} below {@code /store/}. */
    public HostileServer(Path folder) {
        try {
            server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 16);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        server.setExecutor(threads);
        server.createContext("/", exchange -> {
            String key = exchange.getRequestURI().getPath().replaceFirst("^/store/", "");
            int n = requests.computeIfAbsent(key, k -> new AtomicInteger()).incrementAndGet();
            try (exchange) {
                Behaviour b = behaviours.get(key);
                if (b != null) b.answer(exchange, n);
                else serve(exchange, folder.resolve(key));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } catch (IOException e) {
                // the client hung up, as it should on a body past its bound or a timeout
            }
        });
        server.start();
    }

    /** {@return the store's base URL} */
    public URI base() {
        return URI.create("http://127.0.0.1:" + server.getAddress().getPort() + "/store/");
    }

    /** {@return the port} */
    int port() {
        return server.getAddress().getPort();
    }

    /** Answers {@code key} with {@code b} instead of the folder's file. */
    void on(String key, Behaviour b) {
        behaviours.put(key, b);
    }

    /** {@return how many requests {@code key} received} */
    int requests(String key) {
        return requests.getOrDefault(key, new AtomicInteger()).get();
    }

    /** Sends {@code body} with status 200 and a Content-Length of {@code declared} (0: chunked). */
    static void send(HttpExchange exchange, byte[] body, long declared) throws IOException {
        exchange.sendResponseHeaders(200, declared);
        try (OutputStream out = exchange.getResponseBody()) {
            out.write(body);
        }
    }

    private static void serve(HttpExchange exchange, Path file) throws IOException {
        if (!Files.isRegularFile(file)) {
            exchange.sendResponseHeaders(404, -1);
            return;
        }
        byte[] body = Files.readAllBytes(file);
        send(exchange, body, body.length);
    }

    @Override
    public void close() {
        server.stop(0);
        threads.shutdownNow();
    }
}
