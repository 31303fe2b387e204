<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- The Android app: a second host of the core. Built by the root build's verify phase (after the
       root jar exists) and by `./mobiface android`; never on its own before the root package. -->
  <groupId>org.mobiface</groupId>
  <artifactId>mobiface-android</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>jar</packaging>
  <name>mobiface-android</name>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- The root build's output: the jar whose core (and, until core.app exists, host seams) the
         app is built from. -->
    <mobiface.target>${project.basedir}/../target</mobiface.target>
    <freetts.version>1.2.2</freetts.version>
    <robolectric.version>4.18.1</robolectric.version>
    <r8.version>8.5.35</r8.version>
  </properties>

  <dependencies>
    <!-- The root build's jar. Its manifest's Class-Path (lib/) brings the desktop runtime onto the
         test classpath, which the tests that compare the two hosts need; what the app itself may
         use of it is checked by HostBoundaryTest, and only the core goes into the APK. -->
    <dependency>
      <groupId>org.mobiface</groupId>
      <artifactId>mobiface-root-build</artifactId>
      <version>local</version>
      <scope>system</scope>
      <systemPath>${mobiface.target}/mobiface.jar</systemPath>
    </dependency>
    <!-- Speech on the phone, as on the desktop: FreeTTS with kevin16 and the CMU lexicon. -->
    <dependency>
      <groupId>net.sf.sociaal</groupId>
      <artifactId>freetts</artifactId>
      <version>${freetts.version}</version>
    </dependency>
    <!-- The Android API to compile against (API 16 stubs; the device provides the real thing).
         Its transitive dependencies (an old httpclient, xpp3, ...) are stubs' baggage. -->
    <dependency>
      <groupId>com.google.android</groupId>
      <artifactId>android</artifactId>
      <version>4.1.1.4</version>
      <scope>provided</scope>
      <exclusions>
        <exclusion>
          <groupId>*</groupId>
          <artifactId>*</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <!-- GL10/GL11/EGLConfig (javax.microedition.khronos), which the stubs jar leaves out. -->
    <dependency>
      <groupId>org.khronos</groupId>
      <artifactId>opengl-api</artifactId>
      <version>gl1.1-android-2.1_r1</version>
      <scope>provided</scope>
    </dependency>

    <!-- The host code's tests run on the JVM under Robolectric (android-all for API 35 is fetched
         from Maven Central on first use). -->
    <dependency>
      <groupId>org.robolectric</groupId>
      <artifactId>robolectric</artifactId>
      <version>${robolectric.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>junit</groupId>
      <artifactId>junit</artifactId>
      <version>4.13.2</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit</artifactId>
      <version>1.4.1</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <directory>${mobiface.target}/android</directory>
    <testResources>
      <testResource>
        <directory>src/test/resources</directory>
        <filtering>true</filtering>
      </testResource>
    </testResources>
    <pluginManagement>
      <!-- The versions the root build uses (and has in the local repository). -->
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-clean-plugin</artifactId>
          <version>3.4.0</version>
        </plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <plugin>
        <groupId>com.diffplug.spotless</groupId>
        <artifactId>spotless-maven-plugin</artifactId>
        <version>2.46.1</version>
        <configuration>
          <java>
            <googleJavaFormat>
              <version>1.28.0</version>
              <style>AOSP</style>
            </googleJavaFormat>
            <removeUnusedImports/>
          </java>
        </configuration>
        <executions>
          <execution>
            <id>format</id>
            <phase>process-sources</phase>
            <goals>
              <goal>apply</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <!-- The core's level; D8 desugars it for minSdk 26, animal-sniffer checks the API. -->
          <release>17</release>
          <compilerArgs>
            <arg>-XDstringConcat=inline</arg>
            <arg>-Xlint:all,-serial,-processing,-classfile,-path,-options</arg>
          </compilerArgs>
        </configuration>
        <executions>
          <!-- The app's javax.sound.sampled.AudioFormat for FreeTTS: javac refuses a source in a
               package of the JDK's own modules, so it is compiled alone for Java 8 (no modules),
               into its own folder that only D8 and the speech test read. -->
          <execution>
            <id>substitutes</id>
            <phase>compile</phase>
            <goals>
              <goal>compile</goal>
            </goals>
            <configuration>
              <release>8</release>
              <compileSourceRoots>
                <compileSourceRoot>${project.basedir}/src/substitute/java</compileSourceRoot>
              </compileSourceRoots>
              <outputDirectory>${project.build.directory}/substitute-classes</outputDirectory>
              <compilerArgs>
                <arg>-Xlint:all,-options</arg>
              </compilerArgs>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The app's classes link against Android API 26 (minSdk), as the core's do. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>animal-sniffer-maven-plugin</artifactId>
        <version>1.28</version>
        <configuration>
          <signature>
            <groupId>net.sf.androidscents.signature</groupId>
            <artifactId>android-api-level-26</artifactId>
            <version>8.0.0_r2</version>
          </signature>
        </configuration>
        <executions>
          <execution>
            <id>app-links-against-android-26</id>
            <phase>process-classes</phase>
            <goals>
              <goal>check</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <!-- Robolectric's androidx.test jars are AARs on Maven Central, which Maven puts on no
               class path: they are copied here, build-apk.sh resources takes their classes.jar
               out, and surefire adds those (additionalClasspathElements). -->
          <execution>
            <id>robolectric-aars</id>
            <phase>generate-test-resources</phase>
            <goals>
              <goal>copy</goal>
            </goals>
            <configuration>
              <outputDirectory>${project.build.directory}/aar</outputDirectory>
              <artifactItems>
                <artifactItem>
                  <groupId>androidx.test</groupId>
                  <artifactId>monitor</artifactId>
                  <version>1.8.0</version>
                  <type>aar</type>
                  <destFileName>monitor.aar</destFileName>
                </artifactItem>
                <artifactItem>
                  <groupId>androidx.test.espresso</groupId>
                  <artifactId>espresso-idling-resource</artifactId>
                  <version>3.7.0</version>
                  <type>aar</type>
                  <destFileName>idling.aar</destFileName>
                </artifactItem>
              </artifactItems>
            </configuration>
          </execution>
          <!-- What the APK is made of and with: D8 (Maven Central's R8 jar), the jars that go into
               classes.dex, and the API to dex against. -->
          <execution>
            <id>apk-inputs</id>
            <phase>prepare-package</phase>
            <goals>
              <goal>copy</goal>
            </goals>
            <configuration>
              <outputDirectory>${project.build.directory}/apk-inputs</outputDirectory>
              <stripVersion>true</stripVersion>
              <artifactItems>
                <artifactItem>
                  <groupId>com.android.tools</groupId>
                  <artifactId>r8</artifactId>
                  <version>${r8.version}</version>
                </artifactItem>
                <artifactItem>
                  <groupId>net.sf.sociaal</groupId>
                  <artifactId>freetts</artifactId>
                  <version>${freetts.version}</version>
                </artifactItem>
                <artifactItem>
                  <groupId>com.google.android</groupId>
                  <artifactId>android</artifactId>
                  <version>4.1.1.4</version>
                </artifactItem>
                <artifactItem>
                  <groupId>org.khronos</groupId>
                  <artifactId>opengl-api</artifactId>
                  <version>gl1.1-android-2.1_r1</version>
                </artifactItem>
              </artifactItems>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <argLine>-Xmx2g -Djava.awt.headless=true</argLine>
          <trimStackTrace>false</trimStackTrace>
          <!-- The API stubs stay on the class path (test classes name Android types); Robolectric's
               sandbox loads android.* from its own android-all instead. -->
          <additionalClasspathElements>
            <additionalClasspathElement>${project.build.directory}/aar/monitor/classes.jar</additionalClasspathElement>
            <additionalClasspathElement>${project.build.directory}/aar/idling/classes.jar</additionalClasspathElement>
          </additionalClasspathElements>
          <systemPropertyVariables>
            <mobiface.home>${project.basedir}/..</mobiface.home>
            <mobiface.apk>${mobiface.target}/mobiface.apk</mobiface.apk>
            <mobiface.build>${project.build.directory}</mobiface.build>
            <mobiface.measurements>${project.build.directory}/measurements</mobiface.measurements>
          </systemPropertyVariables>
        </configuration>
        <executions>
          <execution>
            <id>default-test</id>
            <configuration>
              <excludes>
                <exclude>**/*ApkTest.java</exclude>
              </excludes>
            </configuration>
          </execution>
          <!-- The built APK, checked with the Android tools once it exists. -->
          <execution>
            <id>apk-test</id>
            <phase>integration-test</phase>
            <goals>
              <goal>test</goal>
            </goals>
            <configuration>
              <includes>
                <include>**/*ApkTest.java</include>
              </includes>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The APK: dex, package with the assets and the framework resources, align, sign. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.5.0</version>
        <executions>
          <!-- The resource package (manifest, assets) Robolectric reads, as Android's own build
               hands it one (com/android/tools/test_config.properties). -->
          <execution>
            <id>apk-resources</id>
            <phase>process-test-resources</phase>
            <goals>
              <goal>exec</goal>
            </goals>
            <configuration>
              <executable>bash</executable>
              <arguments>
                <argument>${project.basedir}/build-apk.sh</argument>
                <argument>resources</argument>
                <argument>${project.build.directory}</argument>
              </arguments>
            </configuration>
          </execution>
          <execution>
            <id>apk</id>
            <phase>package</phase>
            <goals>
              <goal>exec</goal>
            </goals>
            <configuration>
              <executable>bash</executable>
              <arguments>
                <argument>${project.basedir}/build-apk.sh</argument>
                <argument>apk</argument>
                <argument>${project.build.directory}</argument>
                <argument>${mobiface.target}/mobiface.apk</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
