package tiger.volume.io;

import java.nio.file.Path;

/** One DICOM file as parsed: its transfer syntax, the attributes kept, and where its pixels lie. */
record DicomFile(Path file, DicomSyntax syntax, DicomElements elements, DicomPixelData pixels) {}
