package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.tf.TransferFunctionImage;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

class VtkPeerTest {
    @TempDir
    Path folder;

    @Test
    void theRawFileHoldsTheStoredVoxelsLittleEndianXFastest() throws Exception {
        ByteBuffer data = ByteBuffer.allocate(2 * 3 * 2).order(ByteOrder.LITTLE_ENDIAN);
        for (int n = 0; n < 6; n++) data.putShort((short) (1000 * n + 7));
        Volume volume =
                Volume.builder(3, 2, 1, VoxelType.UINT16).data(data.flip()).build();
        Path raw = folder.resolve("sub/v.raw");
        VtkPeer.writeRaw(volume, raw);
        byte[] bytes = Files.readAllBytes(raw);
        assertEquals(12, bytes.length);
        // voxel (1, 1, 0) is linear index 4: 4007 = 0x0FA7, low byte first
        assertArrayEquals(new byte[] {(byte) 0xA7, 0x0F}, new byte[] {bytes[8], bytes[9]});
    }

    @Test
    void theTfFileHasOnePointPerTexelCentre() {
        TransferFunctionImage table = TransferFunctionImage.fromRgba(2, 1, new float[] {1, 0, 0, 0.25f, 0, 0, 1, 1});
        JsonObject tf = JsonParser.parseString(VtkPeer.transferFunction(table)).getAsJsonObject();
        JsonArray colour = tf.getAsJsonArray("color"), opacity = tf.getAsJsonArray("opacity");
        assertEquals(2, colour.size());
        assertEquals("[0.25,1.0,0.0,0.0]", colour.get(0).toString());
        assertEquals("[0.75,0.0,0.0,1.0]", colour.get(1).toString());
        assertEquals("[0.25,0.25]", opacity.get(0).toString());
        assertTrue(opacity.get(1).toString().endsWith(",1.0]"), opacity.toString());
    }

    @Test
    void withoutItsPythonThePeerSaysWhatIsMissingAndHowToGetIt() {
        VtkPeer peer = new VtkPeer(folder.resolve("no-python"), folder.resolve("bench_vtk.py"));
        String missing = peer.missing().orElseThrow();
        assertTrue(missing.contains("no Python at") && missing.contains("bench/peer_vtk.sh"), missing);
    }
}
