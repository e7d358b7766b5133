package tiger.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.io.Volumes;

/**
 * {@code .zarray} and {@code .zattrs} documents that lie or ask for what Tiger does not read, each refused when the
 * store is opened, before a voxel is allocated, with a message naming the store, the document and the field; and the
 * multiscales transforms a valid document gives, mapped to each level's spacing.
 */
class MetadataRefusalTest {
    private static final String VALID = "{'zarr_format':2,'shape':[4,4,4],'chunks':[2,2,2],'dtype':'<u2',"
            + "'compressor':null,'fill_value':0,'order':'C','filters':null}";

    @TempDir
    Path dir;

    @ParameterizedTest(name = "{0}")
    @CsvSource(
            delimiter = '|',
            value = {
                "'shape':[4,4,4]|'shape':[2147483639,2147483639,2147483639]|field 'shape' asks for",
                "'shape':[4,4,4]|'shape':[4,4,1e12]|field 'shape[2]' must lie in [1, 2147483639]",
                "'shape':[4,4,4]|'shape':[4,4,1.5]|field 'shape[2]' must be an integer",
                "'shape':[4,4,4]|'shape':[4,-4,4]|field 'shape[1]' must lie in",
                "'shape':[4,4,4]|'shape':[4,4]|field 'shape' has 2 axes",
                "'shape':[4,4,4]|'shape':'4'|field 'shape' must be an array",
                "'chunks':[2,2,2]|'chunks':[1024,1024,1024]|field 'chunks' asks for chunks of 2147483648 bytes",
                "'chunks':[2,2,2]|'chunks':[2,2]|field 'chunks' has 2 entries for 3 axes",
                "'compressor':null|'compressor':{'id':'blosc','cname':'lz4'}|field 'compressor' is blosc, which Tiger does not decode",
                "'compressor':null|'compressor':{'id':'zstd'}|field 'compressor' is 'zstd'; Tiger decodes zlib, gzip or none",
                "'order':'C'|'order':'F'|field 'order' is 'F'; Tiger reads C order",
                "'filters':null|'filters':[{'id':'delta'}]|field 'filters'",
                "'<u2'|'<i8'|field 'dtype' is '<i8'",
                "'<u2'|'|u2'|field 'dtype' is '|u2'",
                "'fill_value':0|'fill_value':70000|field 'fill_value' must lie in [0, 65535]",
                "'fill_value':0|'fill_value':'NaN'|field 'fill_value' must be a number",
                "'zarr_format':2|'zarr_format':3|field 'zarr_format' is 3; Tiger reads Zarr version 2",
                "'dtype':'<u2'|'dtype':null|field 'dtype' is missing",
                "'zarr_format':2,|[1,2,3,|not valid JSON",
            })
    void aZarrayIsRefusedNamingTheField(String from, String to, String expected) {
        ZarrFixture.text(dir.resolve(".zarray"), json(VALID.replace(from, to)));
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                e.getMessage().startsWith(dir.toAbsolutePath().toString())
                        && e.getMessage().contains(".zarray")
                        && e.getMessage().contains(expected),
                e.getMessage());
    }

    @Test
    void bloscIsRefusedWithWhatToDo() {
        ZarrFixture.text(
                dir.resolve(".zarray"), json(VALID.replace("'compressor':null", "'compressor':{'id':'blosc'}")));
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                e.getMessage().contains("rewrite " + dir.toAbsolutePath() + " with compressor zlib or gzip"),
                e.getMessage());
    }

    @Test
    void threeChannelsAreRefused() {
        ZarrFixture.text(
                dir.resolve(".zarray"),
                json(VALID.replace("[4,4,4]", "[3,4,4,4]").replace("[2,2,2]", "[1,2,2,2]")));
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(
                e.getMessage().contains("field 'shape[0]' is 3")
                        && e.getMessage().contains("must have size 1"),
                e.getMessage());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(
            delimiter = '|',
            value = {
                "'path':'0'|'path':'../0'|key '../0' refused: it climbs out of the store",
                "'path':'0'|'path':'/etc'|key '/etc' refused: absolute",
                "'path':'0'|'path':'a?b=1'|key 'a?b=1' refused",
                "'path':'0'|'path':''|key '' refused",
                "'scale':[2,3,4]|'scale':[2,0,4]|field 'multiscales[0].datasets[0].coordinateTransformations[0].scale[1]' must be a finite positive number",
                "'scale':[2,3,4]|'scale':[2,NaN,4]|scale[1]' must be a",
                "'scale':[2,3,4]|'scale':[2,3]|scale' has 2 entries; one per axis (3) expected",
                "'translation':[0,0.5,1]|'translation':[0,Infinity,1]|translation[1]' must be a",
                "'name':'x'|'name':'t'|field 'multiscales[0].axes[2]' is",
                "'type':'scale'|'type':'affine'|type' is 'affine', 'scale' expected here",
                "'datasets':[|'datasets':[],'x':[|field 'multiscales[0].datasets' has 0 levels",
                "'multiscales':[{|'multiscales':[],'y':[{|field 'multiscales' is empty",
                "'multiscales':[{|'omero':{'channels':[{'window':{'min':5,'max':1}}]},'multiscales':[{|field 'omero.channels[0].window' has max 1.0 below min 5.0",
                "'multiscales':[{|'omero':{'channels':[{'window':{'min':'a','max':1}}]},'multiscales':[{|omero.channels[0].window.min",
            })
    void aZattrsIsRefusedNamingTheField(String from, String to, String expected) {
        writeImage(ATTRS.replace(from, to));
        VolumeException e = assertThrows(VolumeException.class, () -> Volumes.read(dir));
        assertTrue(e.getMessage().contains(expected), e.getMessage());
    }

    @Test
    void theLevelsScalesAndTranslationsComposeWithTheImagesOwn() {
        writeImage(ATTRS.replace(
                "'version':'0.4',",
                "'version':'0.4','coordinateTransformations':[{'type':'scale','scale':[10,10,10]},"
                        + "{'type':'translation','translation':[1,2,3]}],"));
        OmeZarr image = OmeZarr.open(new LocalStore(dir));
        assertEquals(1, image.levelCount());
        assertArrayEquals(new double[] {40, 30, 20}, image.level(0).scale(), 0);
        assertArrayEquals(new double[] {13, 7, 1}, image.level(0).translation(), 0);
        Volume v = image.readVolume(0);
        assertEquals(40, v.sx());
        assertEquals(30, v.sy());
        assertEquals(20, v.sz());
        assertEquals(VoxelType.UINT16, v.type());
    }

    private static final String ATTRS = "{'multiscales':[{'version':'0.4','axes':[{'name':'z','type':'space'},"
            + "{'name':'y','type':'space'},{'name':'x','type':'space'}],'datasets':[{'path':'0','coordinateTransformations':"
            + "[{'type':'scale','scale':[2,3,4]},{'type':'translation','translation':[0,0.5,1]}]}]}]}";

    private void writeImage(String attrs) {
        ZarrFixture.text(dir.resolve(".zattrs"), json(attrs));
        ZarrFixture.text(dir.resolve("0/.zarray"), json(VALID));
    }

    private static String json(String singleQuoted) {
        return singleQuoted.replace('\'', '"');
    }
}
