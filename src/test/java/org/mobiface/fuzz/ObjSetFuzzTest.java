package org.mobiface.fuzz;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.format.ModelFolder;
import org.mobiface.core.format.ObjSetReader;
import org.mobiface.export.ImageTextures;

/**
 * The OBJ set reader (OBJ, MTL, targets.txt, textures) on any folder. One input holds several
 * files: each starts with a line {@code === NAME}; bytes before the first such line are {@code
 * neutral.obj}. The seeds are readable OBJ sets in that form.
 */
class ObjSetFuzzTest {
    @ReaderFuzzTest
    void objSet(byte[] input) throws Exception {
        Map<String, byte[]> files = split(input);
        ReaderContract.holds(
                () -> ObjSetReader.read(folder(files), ImageTextures.INSTANCE, new ArrayList<>()));
    }

    static Map<String, byte[]> split(byte[] input) {
        Map<String, byte[]> files = new LinkedHashMap<>();
        String name = ObjSetReader.NEUTRAL;
        int start = 0;
        int i = 0;
        while (i <= input.length) {
            boolean lineStart = i == 0 || input[i - 1] == '\n';
            if (i == input.length || (lineStart && startsWith(input, i, "=== "))) {
                if (i > start || i == input.length) {
                    files.put(name, java.util.Arrays.copyOfRange(input, start, i));
                }
                if (i == input.length) {
                    break;
                }
                int end = i;
                while (end < input.length && input[end] != '\n') {
                    end++;
                }
                name = new String(input, i + 4, end - i - 4, StandardCharsets.UTF_8).trim();
                start = Math.min(input.length, end + 1);
                i = start;
                continue;
            }
            i++;
        }
        return files;
    }

    private static boolean startsWith(byte[] b, int at, String prefix) {
        if (at + prefix.length() > b.length) {
            return false;
        }
        for (int k = 0; k < prefix.length(); k++) {
            if (b[at + k] != prefix.charAt(k)) {
                return false;
            }
        }
        return true;
    }

    private static ModelFolder folder(Map<String, byte[]> files) {
        return new ModelFolder() {
            @Override
            public String name() {
                return "fuzz";
            }

            @Override
            public List<String> list() {
                List<String> names = new ArrayList<>(files.keySet());
                names.sort(null);
                return names;
            }

            @Override
            public byte[] read(String fileName) {
                byte[] b = files.get(fileName);
                return b == null ? null : b.clone();
            }
        };
    }
}
