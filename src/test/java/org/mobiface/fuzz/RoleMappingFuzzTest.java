package org.mobiface.fuzz;

import java.io.ByteArrayInputStream;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.rig.TargetRoles;

/**
 * Role mappings ({@code *.roles}) on any bytes, and the mapping applied to a model's target names
 * (where its patterns run).
 */
class RoleMappingFuzzTest {
    private static final List<String> NAMES =
            Arrays.asList(
                    "viseme_aa", "jawOpen", "mouthSmileLeft", "eyeBlinkLeft", "Fcl_MTH_A", "joy");

    @ReaderFuzzTest
    void mapping(byte[] input) throws Exception {
        ReaderContract.holds(
                () ->
                        TargetRoles.resolve(
                                NAMES,
                                RoleMapping.read("fuzz.roles", new ByteArrayInputStream(input))));
    }
}
