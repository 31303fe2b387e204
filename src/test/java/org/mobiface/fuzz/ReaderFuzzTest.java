package org.mobiface.fuzz;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Timeout;

/**
 * A Jazzer fuzz test of one reader (docs/fuzzing.md). Without {@code JAZZER_FUZZ} it runs as a
 * regression test over the committed inputs ({@code <Class>Inputs/<method>/} beside the test class:
 * seeds and every crash found); with it Jazzer mutates inputs guided by coverage for {@code
 * jazzer.max_duration} (default here 20 s). The wall-clock limit only catches hangs (a loaded
 * machine must not fail a fast input); the one-second contract is {@link ReaderContract}'s, in CPU
 * time.
 */
@Target(ElementType.METHOD)
@Retention(RetentionPolicy.RUNTIME)
@Timeout(value = 30, unit = TimeUnit.SECONDS)
@FuzzTest(maxDuration = "20s")
public @interface ReaderFuzzTest {}
