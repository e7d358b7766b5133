package tiger.volume.io;

import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Map;
import tiger.volume.VolumeException;

/**
 * The DICOM transfer syntaxes read: the three native ones, Deflated Explicit VR Little Endian, RLE Lossless and JPEG
 * baseline, extended and lossless (see {@link DicomFrames} for which decoder takes which). The data set of every
 * encapsulated syntax is explicit VR little endian.
 */
enum DicomSyntax {
    IMPLICIT_LITTLE("1.2.840.10008.1.2", "Implicit VR Little Endian", false, ByteOrder.LITTLE_ENDIAN),
    EXPLICIT_LITTLE("1.2.840.10008.1.2.1", "Explicit VR Little Endian", true, ByteOrder.LITTLE_ENDIAN),
    EXPLICIT_BIG("1.2.840.10008.1.2.2", "Explicit VR Big Endian", true, ByteOrder.BIG_ENDIAN),
    DEFLATED("1.2.840.10008.1.2.1.99", "Deflated Explicit VR Little Endian", true, ByteOrder.LITTLE_ENDIAN),
    RLE("1.2.840.10008.1.2.5", "RLE Lossless", true, ByteOrder.LITTLE_ENDIAN),
    JPEG_BASELINE("1.2.840.10008.1.2.4.50", "JPEG Baseline", true, ByteOrder.LITTLE_ENDIAN),
    JPEG_EXTENDED("1.2.840.10008.1.2.4.51", "JPEG Extended", true, ByteOrder.LITTLE_ENDIAN),
    JPEG_LOSSLESS("1.2.840.10008.1.2.4.57", "JPEG Lossless", true, ByteOrder.LITTLE_ENDIAN),
    JPEG_LOSSLESS_SV1("1.2.840.10008.1.2.4.70", "JPEG Lossless SV1", true, ByteOrder.LITTLE_ENDIAN);

    /** Syntaxes refused, by UID: their name and what to do instead. */
    private static final Map<String, String> REFUSED = Map.of(
            "1.2.840.10008.1.2.4.80",
            "JPEG-LS Lossless",
            "1.2.840.10008.1.2.4.81",
            "JPEG-LS Near-Lossless",
            "1.2.840.10008.1.2.4.90",
            "JPEG 2000 Lossless",
            "1.2.840.10008.1.2.4.91",
            "JPEG 2000",
            "1.2.840.10008.1.2.4.92",
            "JPEG 2000 Part 2 Lossless",
            "1.2.840.10008.1.2.4.93",
            "JPEG 2000 Part 2",
            "1.2.840.10008.1.2.4.201",
            "HTJ2K Lossless",
            "1.2.840.10008.1.2.4.202",
            "HTJ2K Lossless RPCL",
            "1.2.840.10008.1.2.4.203",
            "HTJ2K");

    final String uid;
    final String label;
    final boolean explicitVr;
    final ByteOrder order;

    DicomSyntax(String uid, String label, boolean explicitVr, ByteOrder order) {
        this.uid = uid;
        this.label = label;
        this.explicitVr = explicitVr;
        this.order = order;
    }

    /** Whether the pixel data are encapsulated (compressed frames in fragments). */
    boolean encapsulated() {
        return ordinal() >= RLE.ordinal();
    }

    boolean jpeg() {
        return ordinal() >= JPEG_BASELINE.ordinal();
    }

    /** The syntax of {@code uid}, or a refusal that names it and the tool that transcodes it to one read here. */
    static DicomSyntax of(Path file, String uid) throws VolumeException {
        for (DicomSyntax s : values()) {
            if (s.uid.equals(uid)) return s;
        }
        String name = REFUSED.get(uid);
        if (name != null) {
            String tool = name.startsWith("JPEG-LS")
                    ? "dcmtk's dcmdjpls IN OUT or gdcm's gdcmconv --raw IN OUT"
                    : "gdcm's gdcmconv --raw IN OUT";
            throw new VolumeException(
                    file,
                    "transfer syntax " + uid + " (" + name + ") is compressed with a codec"
                            + " not read here; decompress the series first, e.g. with " + tool);
        }
        throw new VolumeException(
                file,
                "transfer syntax '" + uid + "' is not one read here (native, deflated, RLE"
                        + " Lossless, JPEG baseline, extended and lossless); gdcmconv --raw IN OUT transcodes it");
    }
}
