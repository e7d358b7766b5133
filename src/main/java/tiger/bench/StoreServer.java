package tiger.bench;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicLong;
import tiger.volume.VolumeException;
import tiger.volume.zarr.LocalStore;

/**
 * A static HTTP server over a store folder on 127.0.0.1, for the streaming benchmark and tests: {@code GET /KEY}
 * answers the key's file through a {@link LocalStore} (so no key leaves the folder), 404 for a missing key (an
 * omitted chunk), 400 for a refused key, 405 for anything but GET and HEAD. Counts requests and bytes served.
 */
public final class StoreServer implements AutoCloseable {
    static {
        // The JDK server writes a response's headers and body apart; with Nagle's algorithm on, the body then waits
        // for the client's delayed ACK, 40 ms a request on Linux (opening the 64 GiB store's 9 keys took 0.37 s, 0.06
        // with this). Servers made for files (nginx, S3) send without that wait. Read once, as the first server starts.
        System.setProperty("sun.net.httpserver.nodelay", "true");
    }

    private final LocalStore store;
    private final HttpServer server;
    private final ExecutorService threads;
    private final AtomicLong requests = new AtomicLong(), bytesServed = new AtomicLong();

    /**
     * Serves {@code folder} on a free port of 127.0.0.1, from {@code threads} threads.
     *
     * @param folder the store folder
     * @param threads the threads that answer requests, at least 1
     * @throws VolumeException when the folder is no folder
     * @throws IOException when no port can be bound
     */
    public StoreServer(Path folder, int threads) throws IOException {
        this.store = new LocalStore(folder);
        this.server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 64);
        this.threads = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "tiger-store-server");
            t.setDaemon(true);
            return t;
        });
        server.setExecutor(this.threads);
        server.createContext("/", this::answer);
        server.start();
    }

    /** {@return the store's URL, {@code http://127.0.0.1:PORT/}} */
    public URI uri() {
        return URI.create("http://127.0.0.1:" + server.getAddress().getPort() + "/");
    }

    /** {@return the requests answered so far} */
    public long requests() {
        return requests.get();
    }

    /** {@return the body bytes sent so far} */
    public long bytesServed() {
        return bytesServed.get();
    }

    /** Stops the server at once. */
    @Override
    public void close() {
        server.stop(0);
        threads.shutdownNow();
    }

    private void answer(HttpExchange exchange) throws IOException {
        try (exchange) {
            requests.incrementAndGet();
            String method = exchange.getRequestMethod();
            if (!method.equals("GET") && !method.equals("HEAD")) {
                exchange.sendResponseHeaders(405, -1);
                return;
            }
            Optional<byte[]> value;
            try {
                value = store.read(exchange.getRequestURI().getRawPath().substring(1), Integer.MAX_VALUE - 8);
            } catch (VolumeException e) {
                exchange.sendResponseHeaders(400, -1);
                return;
            }
            if (value.isEmpty()) {
                exchange.sendResponseHeaders(404, -1);
                return;
            }
            byte[] body = value.get();
            exchange.getResponseHeaders().set("Content-Type", "application/octet-stream");
            exchange.sendResponseHeaders(200, method.equals("HEAD") ? -1 : body.length == 0 ? -1 : body.length);
            if (method.equals("GET")) {
                try (OutputStream out = exchange.getResponseBody()) {
                    out.write(body);
                }
                bytesServed.addAndGet(body.length);
            }
        }
    }
}
