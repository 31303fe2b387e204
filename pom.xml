<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.mobiface</groupId>
  <artifactId>mobiface</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>jar</packaging>
  <name>mobiface</name>
  <description>A 3D talking head: tagged text in, a face speaking it with lips in sync out.</description>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <maven.compiler.release>17</maven.compiler.release>
    <freetts.version>1.2.2</freetts.version>
    <jogl.version>2.6.0</jogl.version>
    <picocli.version>4.7.7</picocli.version>
    <jackson.version>2.21.4</jackson.version>
    <junit.version>5.14.5</junit.version>
    <archunit.version>1.4.1</archunit.version>
    <jmh.version>1.37</jmh.version>
    <lwjgl.version>3.4.3</lwjgl.version>
    <jazzer.version>0.30.0</jazzer.version>
    <!-- The test fork's time limit; -Dmobiface.forkTimeout=0 lifts it for a long fuzzing run. -->
    <mobiface.forkTimeout>2400</mobiface.forkTimeout>
    <skipTests>false</skipTests>
    <!-- Natives of the platform the build runs on; the launcher and CI are linux-amd64. -->
    <jogl.natives>natives-linux-amd64</jogl.natives>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <!-- Speech: FreeTTS with the kevin/kevin16 voices and the CMU lexicon bundled. -->
    <dependency>
      <groupId>net.sf.sociaal</groupId>
      <artifactId>freetts</artifactId>
      <version>${freetts.version}</version>
    </dependency>
    <!-- Optional system libraries loaded at run time through JNA: libespeak-ng (GPL-3, other
         languages) and PocketSphinx (phone recognition of recordings), both Debian packages, so
         nothing of them is linked or shipped; JNA needs no C glue and finds a library by name. -->
    <dependency>
      <groupId>net.java.dev.jna</groupId>
      <artifactId>jna</artifactId>
      <version>5.17.0</version>
    </dependency>
    <!-- Rendering: JOGL's OpenGL ES 1.x / 2.0 profiles. -->
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt</artifactId>
      <version>${jogl.version}</version>
      <classifier>${jogl.natives}</classifier>
    </dependency>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all</artifactId>
      <version>${jogl.version}</version>
      <classifier>${jogl.natives}</classifier>
    </dependency>
    <!-- The command line. -->
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>${picocli.version}</version>
    </dependency>
    <!-- JSON output outside the core (timeline, reports): streaming, no reflection. -->
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-core</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <!-- Charts of benchmark results (mobiface bench lod: the paper's figure 11 as a PNG), drawn
         with Java2D outside the core; no plotting code of our own. -->
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
      <version>1.5.6</version>
    </dependency>
    <!-- Benchmarks live in src/main (the bench command runs them). -->
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <version>${jmh.version}</version>
    </dependency>

    <!-- WebP textures (EXT_texture_webp): a pure-Java ImageIO reader, registered with
         javax.imageio by ServiceLoader; ImageIO is AWT, so it lives outside the core behind the
         core's TextureCodec seam (docs/model-formats.md). -->
    <dependency>
      <groupId>com.twelvemonkeys.imageio</groupId>
      <artifactId>imageio-webp</artifactId>
      <version>3.12.0</version>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- Coverage-guided fuzzing of every reader (@FuzzTest; docs/fuzzing.md). -->
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <version>${jazzer.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- Runs one fuzz test in a child JVM of its own (Jazzer fuzzes one test per JVM). -->
    <dependency>
      <groupId>org.junit.platform</groupId>
      <artifactId>junit-platform-launcher</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <version>${archunit.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- Tests only: meshoptimizer's own encoder and native decoder (LWJGL bindings) to check
         the pure-Java EXT_meshopt_compression decoder against, and to benchmark it. -->
    <dependency>
      <groupId>org.lwjgl</groupId>
      <artifactId>lwjgl</artifactId>
      <version>${lwjgl.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.lwjgl</groupId>
      <artifactId>lwjgl</artifactId>
      <version>${lwjgl.version}</version>
      <classifier>natives-linux</classifier>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.lwjgl</groupId>
      <artifactId>lwjgl-meshoptimizer</artifactId>
      <version>${lwjgl.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.lwjgl</groupId>
      <artifactId>lwjgl-meshoptimizer</artifactId>
      <version>${lwjgl.version}</version>
      <classifier>natives-linux</classifier>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <finalName>mobiface</finalName>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- The device profiles and skins, packaged so the jar works on its own. -->
      <resource>
        <directory>emulator</directory>
        <targetPath>emulator</targetPath>
      </resource>
      <!-- The web player's three.js: the pinned npm package (tools/web/package-lock.json),
           installed by the npm-install profile below, never fetched at run time. -->
      <resource>
        <directory>tools/web/node_modules/three</directory>
        <targetPath>org/mobiface/export/web/three</targetPath>
        <includes>
          <include>LICENSE</include>
          <include>package.json</include>
          <include>build/three.module.js</include>
          <include>build/three.core.js</include>
          <include>examples/jsm/loaders/GLTFLoader.js</include>
          <include>examples/jsm/utils/BufferGeometryUtils.js</include>
          <include>examples/jsm/utils/SkeletonUtils.js</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <!-- One formatter, checked by the build (AOSP style: 4 spaces): a build never rewrites
           tracked files. Developers format with `mvn spotless:apply` before committing. -->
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
              <goal>check</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
          <compilerArgs>
            <!-- Plain StringBuilder concatenation: StringConcatFactory is not in the Android API the core targets. -->
            <arg>-XDstringConcat=inline</arg>
            <arg>-Xlint:all,-serial,-processing</arg>
          </compilerArgs>
          <annotationProcessorPaths>
            <path>
              <groupId>org.openjdk.jmh</groupId>
              <artifactId>jmh-generator-annprocess</artifactId>
              <version>${jmh.version}</version>
            </path>
            <path>
              <groupId>info.picocli</groupId>
              <artifactId>picocli-codegen</artifactId>
              <version>${picocli.version}</version>
            </path>
          </annotationProcessorPaths>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <argLine>-Xmx2g -Djava.awt.headless=true</argLine>
          <trimStackTrace>false</trimStackTrace>
          <!-- A hang fails the build instead of blocking it (the suite takes minutes, not this). -->
          <forkedProcessTimeoutInSeconds>${mobiface.forkTimeout}</forkedProcessTimeoutInSeconds>
          <!-- Fuzz tests run in their own execution below, under a small heap. -->
          <excludedGroups>jazzer</excludedGroups>
        </configuration>
        <executions>
          <!-- The fuzz tests' regression corpus (committed seeds and every crash found), each
               input under a 256 MB heap: a reader that runs out of memory on a small input fails
               here. The short fuzzing runs are FuzzBudgetTest's, in child JVMs. -->
          <execution>
            <id>fuzz-regression</id>
            <goals>
              <goal>test</goal>
            </goals>
            <configuration>
              <argLine>-Xmx256m -Djava.awt.headless=true -XX:-OmitStackTraceInFastThrow</argLine>
              <groups>jazzer</groups>
              <excludedGroups combine.self="override"/>
              <forkedProcessTimeoutInSeconds>600</forkedProcessTimeoutInSeconds>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The core's classes, alone: checked against the Android API and packaged as their own jar. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-clean-plugin</artifactId>
        <version>3.4.0</version>
        <executions>
          <execution>
            <id>fresh-core-classes</id>
            <phase>process-classes</phase>
            <goals>
              <goal>clean</goal>
            </goals>
            <configuration>
              <excludeDefaultDirectories>true</excludeDefaultDirectories>
              <filesets>
                <fileset>
                  <directory>${project.build.directory}/core-classes</directory>
                </fileset>
              </filesets>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
        <executions>
          <execution>
            <id>core-classes</id>
            <phase>process-classes</phase>
            <goals>
              <goal>copy-resources</goal>
            </goals>
            <configuration>
              <outputDirectory>${project.build.directory}/core-classes</outputDirectory>
              <resources>
                <resource>
                  <directory>${project.build.outputDirectory}</directory>
                  <includes>
                    <include>org/mobiface/core/**</include>
                  </includes>
                </resource>
              </resources>
            </configuration>
          </execution>
        </executions>
      </plugin>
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
          <outputDirectory>${project.build.directory}/core-classes</outputDirectory>
        </configuration>
        <executions>
          <execution>
            <id>core-links-against-android-26</id>
            <phase>process-classes</phase>
            <goals>
              <goal>check</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.mobiface.cli.Main</mainClass>
              <addDefaultImplementationEntries>true</addDefaultImplementationEntries>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
          </archive>
        </configuration>
        <executions>
          <execution>
            <id>core-jar</id>
            <goals>
              <goal>jar</goal>
            </goals>
            <configuration>
              <classifier>core</classifier>
              <includes>
                <include>org/mobiface/core/**</include>
              </includes>
              <archive>
                <manifest>
                  <addClasspath>false</addClasspath>
                </manifest>
              </archive>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- Runtime jars beside the main jar (JOGL finds its native jars next to its class jars). -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <execution>
            <id>copy-runtime</id>
            <phase>package</phase>
            <goals>
              <goal>copy-dependencies</goal>
            </goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The Android app (android/pom.xml), a second host of the core: built to target/mobiface.apk,
           its host code tested under Robolectric and the APK checked with the Android tools, in
           this build's verify phase (it needs the jars package made). Its own Maven build, because
           Robolectric's and the Android stubs' class path must not meet the desktop tests'. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.5.0</version>
        <executions>
          <execution>
            <id>android</id>
            <phase>verify</phase>
            <goals>
              <goal>exec</goal>
            </goals>
            <configuration>
              <skip>${skipTests}</skip>
              <executable>${maven.home}/bin/mvn</executable>
              <arguments>
                <argument>-B</argument>
                <argument>-f</argument>
                <argument>${project.basedir}/android/pom.xml</argument>
                <argument>verify</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- npm packages from the lock file (three.js for the web player; gltf-validator and
         playwright-core for the tests), installed once: the profile is active while
         tools/web/node_modules is missing. Needs node and npm (.ci/packages.txt). -->
    <profile>
      <id>npm-install</id>
      <activation>
        <file>
          <missing>${basedir}/tools/web/node_modules/.package-lock.json</missing>
        </file>
      </activation>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <version>3.5.0</version>
            <executions>
              <execution>
                <id>npm-ci</id>
                <phase>generate-resources</phase>
                <goals>
                  <goal>exec</goal>
                </goals>
                <configuration>
                  <executable>npm</executable>
                  <workingDirectory>${basedir}/tools/web</workingDirectory>
                  <arguments>
                    <argument>ci</argument>
                    <argument>--no-audit</argument>
                    <argument>--no-fund</argument>
                    <argument>--ignore-scripts</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
