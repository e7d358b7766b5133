package tiger.volume.zarr;

import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import tiger.volume.VolumeException;

/**
 * A store over HTTP(S): one GET per key below a base URL, treated as untrusted input. A connection must open within
 * the connect timeout and the whole response, body included, arrive within the response timeout, so a slow server
 * cannot hang the caller; the body is read into a buffer that stops at the bound the metadata promises, whatever
 * Content-Length says; a redirect is followed only within the base URL (another host, scheme, port or a path
 * outside the base is refused); a 404 is a missing key; a 5xx, 429, timeout or broken connection is retried with
 * doubling back-off, then fails with a message naming the URL and the last failure. Thread-safe.
 */
public final class HttpStore implements ZarrStore {
    private static final int MAX_REDIRECTS = 4;

    /**
     * How patient the store is.
     * @param connect the most time a connection may take to open
     * @param response the most time one request may take, from sending it to the body's last byte
     * @param attempts how many times a request is tried before it fails, at least 1
     * @param backoff the wait before the second try, doubled before each later one
     */
    public record Limits(Duration connect, Duration response, int attempts, Duration backoff) {
        /**
         * Checks the limits.
         * @param connect the most time a connection may take to open
         * @param response the most time one request may take, body included
         * @param attempts how many tries, at least 1
         * @param backoff the first wait between tries
         */
        public Limits {
            Objects.requireNonNull(connect);
            Objects.requireNonNull(response);
            Objects.requireNonNull(backoff);
            if (attempts < 1) throw new IllegalArgumentException("attempts must be at least 1, got " + attempts);
            if (connect.isNegative()
                    || connect.isZero()
                    || response.isNegative()
                    || response.isZero()
                    || backoff.isNegative()) {
                throw new IllegalArgumentException("timeouts must be positive and the back-off not negative, got "
                        + connect + ", " + response + ", " + backoff);
            }
        }

        /** {@return 10 s to connect, 60 s per response, 4 attempts, 0.25 s back-off doubling} */
        public static Limits defaults() {
            return new Limits(Duration.ofSeconds(10), Duration.ofSeconds(60), 4, Duration.ofMillis(250));
        }
    }

    private final URI base;
    private final Limits limits;
    private final HttpClient client;

    /**
     * A store below {@code base}.
     * @param base an http or https URL; a missing final {@code /} is added
     * @param limits the timeouts and retries
     * @throws VolumeException when {@code base} is no http(s) URL with a host
     */
    public HttpStore(URI base, Limits limits) throws VolumeException {
        String scheme = base.getScheme() == null ? "" : base.getScheme().toLowerCase(java.util.Locale.ROOT);
        if (!(scheme.equals("http") || scheme.equals("https"))
                || base.getHost() == null
                || base.getRawQuery() != null
                || base.getRawFragment() != null) {
            throw new VolumeException(
                    base.toString(), "not an http(s) URL of a store (scheme, host, path; no query)", null);
        }
        String path = base.getRawPath() == null || base.getRawPath().isEmpty() ? "/" : base.getRawPath();
        this.base = base.resolve(path.endsWith("/") ? path : path + "/");
        this.limits = Objects.requireNonNull(limits);
        this.client = HttpClient.newBuilder()
                .connectTimeout(limits.connect())
                .followRedirects(HttpClient.Redirect.NEVER)
                .build();
    }

    @Override
    public String location() {
        return base.toString();
    }

    @Override
    public Optional<byte[]> read(String key, int maxBytes) throws VolumeException {
        URI uri = base.resolve(StoreKey.check(location(), key));
        Exception last = null;
        for (int attempt = 0; attempt < limits.attempts(); attempt++) {
            if (attempt > 0) pause(uri, limits.backoff().multipliedBy(1L << Math.min(attempt - 1, 20)));
            try {
                return fetch(uri, maxBytes);
            } catch (Transient | IOException | TimeoutException e) {
                last = e;
            }
        }
        throw new VolumeException(
                uri.toString(), "failed after " + limits.attempts() + " attempts; last: " + describe(last), last);
    }

    /** One request, following redirects within the base; empty for a 404. */
    private Optional<byte[]> fetch(URI uri, int maxBytes) throws IOException, TimeoutException, Transient {
        URI at = uri;
        for (int hop = 0; hop <= MAX_REDIRECTS; hop++) {
            HttpRequest request =
                    HttpRequest.newBuilder(at).timeout(limits.response()).GET().build();
            CompletableFuture<HttpResponse<byte[]>> pending = client.sendAsync(
                    request,
                    info -> info.statusCode() == 200
                            ? new BoundedBody(maxBytes)
                            : HttpResponse.BodySubscribers.replacing(null));
            HttpResponse<byte[]> response = await(pending, at);
            int status = response.statusCode();
            if (status == 200) return Optional.of(response.body());
            if (status == 404) return Optional.empty();
            if (status >= 300 && status < 400 && status != 304) {
                at = redirect(at, response);
                continue;
            }
            if (status >= 500 || status == 429) throw new Transient("HTTP " + status);
            throw new VolumeException(at.toString(), "HTTP " + status + " (refused by the server)", null);
        }
        throw new VolumeException(uri.toString(), "more than " + MAX_REDIRECTS + " redirects", null);
    }

    /** The response within the response timeout; on timeout the exchange is cancelled, so no thread stays blocked. */
    private HttpResponse<byte[]> await(CompletableFuture<HttpResponse<byte[]>> pending, URI at)
            throws IOException, TimeoutException {
        try {
            return pending.get(limits.response().toMillis(), TimeUnit.MILLISECONDS);
        } catch (TimeoutException e) {
            pending.cancel(true);
            throw new TimeoutException(
                    "no complete response within " + limits.response().toMillis() + " ms");
        } catch (InterruptedException e) {
            pending.cancel(true);
            Thread.currentThread().interrupt();
            throw new VolumeException(at.toString(), "interrupted", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof BoundedBody.TooLong)
                throw new VolumeException(at.toString(), cause.getMessage(), cause);
            if (cause instanceof IOException) throw (IOException) cause;
            throw new IOException(cause);
        }
    }

    /** Where a redirect leads, if it stays below the base URL. */
    private URI redirect(URI from, HttpResponse<?> response) throws VolumeException {
        String location = response.headers()
                .firstValue("Location")
                .orElseThrow(() -> new VolumeException(
                        from.toString(), "HTTP " + response.statusCode() + " redirect without a Location", null));
        URI to;
        try {
            to = from.resolve(location).normalize();
        } catch (IllegalArgumentException e) {
            throw new VolumeException(from.toString(), "redirect to a malformed URL '" + location + "'", e);
        }
        boolean within = Objects.equals(to.getScheme(), base.getScheme())
                && Objects.equals(to.getHost(), base.getHost())
                && to.getPort() == base.getPort()
                && to.getRawPath() != null
                && to.getRawPath().startsWith(base.getRawPath());
        if (!within) {
            throw new VolumeException(
                    from.toString(), "redirect to " + to + " refused: it leaves the store " + base, null);
        }
        return to;
    }

    private static void pause(URI uri, Duration wait) throws VolumeException {
        try {
            Thread.sleep(wait.toMillis());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new VolumeException(uri.toString(), "interrupted", e);
        }
    }

    private static String describe(Exception e) {
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }

    /** A failure worth another try: a 5xx or 429 answer. */
    private static final class Transient extends Exception {
        private static final long serialVersionUID = 1L;

        Transient(String message) {
            super(message);
        }
    }
}
