package org.mobiface.fuzz;

import static org.junit.platform.engine.discovery.DiscoverySelectors.selectMethod;

import java.io.PrintWriter;
import java.lang.reflect.Method;
import org.junit.platform.launcher.Launcher;
import org.junit.platform.launcher.LauncherDiscoveryRequest;
import org.junit.platform.launcher.core.LauncherDiscoveryRequestBuilder;
import org.junit.platform.launcher.core.LauncherFactory;
import org.junit.platform.launcher.listeners.SummaryGeneratingListener;
import org.junit.platform.launcher.listeners.TestExecutionSummary;

/**
 * Runs one fuzz test in this JVM, as Jazzer wants (it fuzzes one test per JVM): {@code java -cp
 * TEST_CLASSPATH org.mobiface.fuzz.FuzzOne org.mobiface.core.script.ScriptParserFuzzTest#markup}
 * with {@code JAZZER_FUZZ=1} in the environment. Exit code 0 when the test ran and passed, 1
 * otherwise (a finding: its input is saved in the working folder or the inputs directory).
 */
public final class FuzzOne {
    private FuzzOne() {}

    public static void main(String[] args) {
        if (args.length != 1 || !args[0].contains("#")) {
            System.err.println("usage: FuzzOne fully.qualified.Class#method");
            System.exit(2);
        }
        String className = args[0].substring(0, args[0].indexOf('#'));
        String methodName = args[0].substring(args[0].indexOf('#') + 1);
        Class<?> test;
        try {
            test = Class.forName(className);
        } catch (ClassNotFoundException e) {
            System.err.println("fuzz: no test class " + className);
            System.exit(2);
            return;
        }
        Method method = null;
        for (Method m : test.getDeclaredMethods()) {
            if (m.getName().equals(methodName)) {
                method = m;
            }
        }
        if (method == null) {
            System.err.println("fuzz: no method " + methodName + " in " + className);
            System.exit(2);
        }
        LauncherDiscoveryRequest request =
                LauncherDiscoveryRequestBuilder.request()
                        .selectors(selectMethod(test, method))
                        // A fuzzing run is one long invocation: the @Timeout that catches a hang in
                        // the regression run would end it (FuzzBudgetTest limits the process).
                        .configurationParameter("junit.jupiter.execution.timeout.mode", "disabled")
                        .build();
        Launcher launcher = LauncherFactory.create();
        SummaryGeneratingListener summary = new SummaryGeneratingListener();
        launcher.execute(request, summary);
        TestExecutionSummary s = summary.getSummary();
        PrintWriter err = new PrintWriter(System.err, true);
        s.printFailuresTo(err, 40);
        System.err.printf(
                "fuzz: %s: %d passed, %d failed, %d skipped%n",
                args[0],
                s.getTestsSucceededCount(),
                s.getTotalFailureCount(),
                s.getTestsSkippedCount());
        System.exit(s.getTotalFailureCount() == 0 && s.getTestsSucceededCount() > 0 ? 0 : 1);
    }
}
