package org.mobiface.cli;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.Executors;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.mobiface.core.InvalidInputException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code mobiface serve DIR}: a static file server on the loopback interface only, for the web
 * player (browsers refuse module scripts from file://). GET and HEAD, byte ranges (so the audio
 * element can seek), no directory listings, nothing outside DIR.
 */
@Command(
        name = "serve",
        mixinStandardHelpOptions = true,
        description = {
            "Serves a folder (the web player of 'mobiface export --format web') on 127.0.0.1"
                    + " until interrupted. Any other static server works too."
        },
        footer = {
            "",
            "Example:",
            "  mobiface export examples/paper.xml -o player && mobiface serve player",
            ""
        })
final class ServeCommand implements Callable<Integer> {
    private static final Pattern RANGE = Pattern.compile("bytes=(\\d*)-(\\d*)");

    @Parameters(index = "0", paramLabel = "DIR", description = "The folder to serve.")
    Path dir;

    @Option(
            names = "--port",
            paramLabel = "N",
            defaultValue = "8765",
            description = "TCP port on 127.0.0.1 (0: any free port; default ${DEFAULT-VALUE}).")
    int port;

    @Override
    public Integer call() throws IOException, InterruptedException {
        if (!Files.isDirectory(dir)) {
            throw InvalidInputException.of(dir.toString(), "not a folder");
        }
        if (port < 0 || port > 65535) {
            throw InvalidInputException.inField("command line", "--port", "expected 0 to 65535");
        }
        HttpServer server = start(dir, port);
        Path root = dir.toAbsolutePath().normalize().toRealPath();
        String page = Files.isRegularFile(root.resolve("index.html")) ? "index.html" : "";
        // The one line a script waits for (tests read the port from it).
        System.out.println(
                "mobiface: serving "
                        + root
                        + " at http://127.0.0.1:"
                        + server.getAddress().getPort()
                        + "/"
                        + page);
        System.out.flush();
        new CountDownLatch(1).await(); // until the process is stopped
        return 0;
    }

    /** Starts serving {@code dir} on 127.0.0.1:{@code port} (0: any free port); stop() ends it. */
    static HttpServer start(Path dir, int port) throws IOException {
        Path root = dir.toAbsolutePath().normalize().toRealPath();
        HttpServer server;
        try {
            server =
                    HttpServer.create(
                            new InetSocketAddress(InetAddress.getLoopbackAddress(), port), 16);
        } catch (IOException e) {
            throw InvalidInputException.inField(
                    "command line",
                    "--port",
                    "cannot listen on 127.0.0.1:" + port + ": " + e.getMessage());
        }
        server.createContext("/", exchange -> handle(root, exchange));
        server.setExecutor(
                Executors.newFixedThreadPool(
                        4,
                        r -> {
                            Thread t = new Thread(r, "mobiface-serve");
                            t.setDaemon(true);
                            return t;
                        }));
        server.start();
        return server;
    }

    private static void handle(Path root, HttpExchange x) throws IOException {
        try (x) {
            String method = x.getRequestMethod();
            if (!method.equals("GET") && !method.equals("HEAD")) {
                send(x, 405, "method not allowed");
                return;
            }
            String raw = URI.create(x.getRequestURI().getRawPath()).getPath();
            if (raw.endsWith("/")) {
                raw += "index.html";
            }
            Path file = root.resolve(raw.substring(1)).normalize();
            if (!file.startsWith(root)
                    || !Files.isRegularFile(file)
                    || !file.toRealPath().startsWith(root)) {
                send(x, 404, "not found");
                return;
            }
            long size = Files.size(file);
            long from = 0;
            long to = size - 1;
            int status = 200;
            String range = x.getRequestHeaders().getFirst("Range");
            if (range != null) {
                Matcher m = RANGE.matcher(range.trim());
                if (m.matches() && !(m.group(1).isEmpty() && m.group(2).isEmpty())) {
                    if (m.group(1).isEmpty()) {
                        from = Math.max(0, size - Long.parseLong(m.group(2)));
                    } else {
                        from = Long.parseLong(m.group(1));
                        if (!m.group(2).isEmpty()) {
                            to = Math.min(to, Long.parseLong(m.group(2)));
                        }
                    }
                    if (from > to || from >= size) {
                        x.getResponseHeaders().set("Content-Range", "bytes */" + size);
                        send(x, 416, "range not satisfiable");
                        return;
                    }
                    status = 206;
                    x.getResponseHeaders()
                            .set("Content-Range", "bytes " + from + "-" + to + "/" + size);
                }
            }
            long length = to - from + 1;
            x.getResponseHeaders().set("Content-Type", contentType(file));
            x.getResponseHeaders().set("Accept-Ranges", "bytes");
            x.getResponseHeaders().set("Cache-Control", "no-cache");
            if (method.equals("HEAD")) {
                x.getResponseHeaders().set("Content-Length", Long.toString(length));
                x.sendResponseHeaders(status, -1);
                return;
            }
            x.sendResponseHeaders(status, length);
            try (InputStream in = Files.newInputStream(file);
                    OutputStream out = x.getResponseBody()) {
                in.skipNBytes(from);
                byte[] buf = new byte[64 * 1024];
                long left = length;
                while (left > 0) {
                    int n = in.read(buf, 0, (int) Math.min(buf.length, left));
                    if (n < 0) {
                        break;
                    }
                    out.write(buf, 0, n);
                    left -= n;
                }
            }
        } catch (IllegalArgumentException e) {
            // A malformed request path.
            send(x, 400, "bad request");
        }
    }

    private static void send(HttpExchange x, int status, String text) throws IOException {
        byte[] b = text.getBytes(java.nio.charset.StandardCharsets.UTF_8);
        x.getResponseHeaders().set("Content-Type", "text/plain; charset=utf-8");
        x.sendResponseHeaders(status, b.length);
        try (OutputStream out = x.getResponseBody()) {
            out.write(b);
        }
    }

    static String contentType(Path file) {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".html")) {
            return "text/html; charset=utf-8";
        }
        if (n.endsWith(".js") || n.endsWith(".mjs")) {
            return "text/javascript; charset=utf-8";
        }
        if (n.endsWith(".json") || n.endsWith(".gltf")) {
            return n.endsWith(".gltf") ? "model/gltf+json" : "application/json";
        }
        if (n.endsWith(".glb")) {
            return "model/gltf-binary";
        }
        if (n.endsWith(".wav")) {
            return "audio/wav";
        }
        if (n.endsWith(".png")) {
            return "image/png";
        }
        if (n.endsWith(".css")) {
            return "text/css; charset=utf-8";
        }
        return "application/octet-stream";
    }
}
