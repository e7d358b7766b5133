package tiger.volume.io;

/**
 * One DICOM series of a folder, as {@link Volumes#dicomSeries} lists them: its Series Instance UID (empty when the
 * files give none), how many files and frames it has, and why it cannot be read (null when it can).
 */
public record DicomSeriesSummary(String uid, int files, long frames, String refusal) {}
