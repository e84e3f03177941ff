<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
    <modelVersion>4.0.0</modelVersion>

    <groupId>org.robustroute</groupId>
    <artifactId>robustroute-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <packaging>pom</packaging>
    <name>RobustRoute</name>
    <description>Robust vehicle route planning over road and off-road terrain.</description>

    <modules>
        <module>core-graph</module>
        <module>terrain-raster</module>
        <module>robustness</module>
        <module>app</module>
    </modules>

    <properties>
        <maven.compiler.release>17</maven.compiler.release>
        <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
        <!-- Build output folder, relative to each module. Parallel local builds in one tree may set
             -Drr.target=target-NAME so that they do not overwrite each other's classes. -->
        <rr.target>target</rr.target>
        <!-- Absolute path of the repository root, for tests that read ../shared/data and config/. -->
        <rr.root>${maven.multiModuleProjectDirectory}</rr.root>

        <junit.version>5.14.1</junit.version>
        <assertj.version>3.27.3</assertj.version>
        <jqwik.version>1.9.3</jqwik.version>
        <osmosis.version>0.49.2</osmosis.version>
        <!-- the PBF format classes osmosis-pbf ${osmosis.version} is built on (it declares them runtime only) -->
        <osmpbf.version>1.5.0</osmpbf.version>
        <geographiclib.version>2.0</geographiclib.version>
        <picocli.version>4.7.7</picocli.version>
        <jackson.version>2.20.1</jackson.version>
        <sis.version>1.6</sis.version>
        <derby.version>10.15.2.0</derby.version>
        <jfreechart.version>1.5.6</jfreechart.version>
        <flatlaf.version>3.6</flatlaf.version>
        <assertj-swing.version>3.17.1</assertj-swing.version>
        <jazzer.version>0.30.0</jazzer.version>
        <!-- The fuzz profile: which fuzz test class to run (one per run, Jazzer fuzzes one method at a time)
             and for how long (a Jazzer duration such as 30s, 10m, 1h). -->
        <fuzz.test>*FuzzTest</fuzz.test>
        <fuzz.duration>10m</fuzz.duration>
    </properties>

    <dependencyManagement>
        <dependencies>
            <dependency>
                <groupId>org.robustroute</groupId>
                <artifactId>core-graph</artifactId>
                <version>${project.version}</version>
            </dependency>
            <dependency>
                <groupId>org.robustroute</groupId>
                <artifactId>core-graph</artifactId>
                <version>${project.version}</version>
                <type>test-jar</type>
            </dependency>
            <dependency>
                <groupId>org.robustroute</groupId>
                <artifactId>terrain-raster</artifactId>
                <version>${project.version}</version>
            </dependency>
            <dependency>
                <groupId>org.robustroute</groupId>
                <artifactId>robustness</artifactId>
                <version>${project.version}</version>
            </dependency>
            <dependency>
                <groupId>org.junit</groupId>
                <artifactId>junit-bom</artifactId>
                <version>${junit.version}</version>
                <type>pom</type>
                <scope>import</scope>
            </dependency>
            <dependency>
                <groupId>org.assertj</groupId>
                <artifactId>assertj-core</artifactId>
                <version>${assertj.version}</version>
            </dependency>
            <dependency>
                <groupId>net.jqwik</groupId>
                <artifactId>jqwik</artifactId>
                <version>${jqwik.version}</version>
            </dependency>
            <dependency>
                <groupId>org.openstreetmap.osmosis</groupId>
                <artifactId>osmosis-core</artifactId>
                <version>${osmosis.version}</version>
            </dependency>
            <dependency>
                <groupId>org.openstreetmap.osmosis</groupId>
                <artifactId>osmosis-xml</artifactId>
                <version>${osmosis.version}</version>
            </dependency>
            <dependency>
                <groupId>org.openstreetmap.osmosis</groupId>
                <artifactId>osmosis-pbf</artifactId>
                <version>${osmosis.version}</version>
            </dependency>
            <dependency>
                <groupId>org.openstreetmap.pbf</groupId>
                <artifactId>osmpbf</artifactId>
                <version>${osmpbf.version}</version>
            </dependency>
            <dependency>
                <groupId>net.sf.geographiclib</groupId>
                <artifactId>GeographicLib-Java</artifactId>
                <version>${geographiclib.version}</version>
            </dependency>
            <dependency>
                <groupId>info.picocli</groupId>
                <artifactId>picocli</artifactId>
                <version>${picocli.version}</version>
            </dependency>
            <dependency>
                <groupId>com.fasterxml.jackson.dataformat</groupId>
                <artifactId>jackson-dataformat-yaml</artifactId>
                <version>${jackson.version}</version>
            </dependency>
            <dependency>
                <groupId>com.fasterxml.jackson.core</groupId>
                <artifactId>jackson-databind</artifactId>
                <version>${jackson.version}</version>
            </dependency>
            <dependency>
                <groupId>com.fasterxml.jackson.core</groupId>
                <artifactId>jackson-core</artifactId>
                <version>${jackson.version}</version>
            </dependency>
            <dependency>
                <groupId>org.apache.sis.storage</groupId>
                <artifactId>sis-geotiff</artifactId>
                <version>${sis.version}</version>
            </dependency>
            <dependency>
                <groupId>org.apache.sis.non-free</groupId>
                <artifactId>sis-embedded-data</artifactId>
                <version>${sis.version}</version>
            </dependency>
            <dependency>
                <groupId>org.apache.derby</groupId>
                <artifactId>derby</artifactId>
                <version>${derby.version}</version>
            </dependency>
            <dependency>
                <groupId>org.jfree</groupId>
                <artifactId>jfreechart</artifactId>
                <version>${jfreechart.version}</version>
            </dependency>
            <dependency>
                <groupId>com.formdev</groupId>
                <artifactId>flatlaf</artifactId>
                <version>${flatlaf.version}</version>
            </dependency>
            <dependency>
                <groupId>com.code-intelligence</groupId>
                <artifactId>jazzer-junit</artifactId>
                <version>${jazzer.version}</version>
            </dependency>
            <dependency>
                <groupId>org.assertj</groupId>
                <artifactId>assertj-swing</artifactId>
                <version>${assertj-swing.version}</version>
            </dependency>
        </dependencies>
    </dependencyManagement>

    <dependencies>
        <dependency>
            <groupId>org.junit.jupiter</groupId>
            <artifactId>junit-jupiter</artifactId>
            <scope>test</scope>
        </dependency>
        <dependency>
            <groupId>org.assertj</groupId>
            <artifactId>assertj-core</artifactId>
            <scope>test</scope>
        </dependency>
        <dependency>
            <groupId>net.jqwik</groupId>
            <artifactId>jqwik</artifactId>
            <scope>test</scope>
        </dependency>
        <!-- Coverage-guided fuzzing of the readers: @FuzzTest methods replay their committed seed corpus
             (src/test/resources/.../*FuzzTestInputs/) as ordinary tests; the fuzz profile fuzzes one of them. -->
        <dependency>
            <groupId>com.code-intelligence</groupId>
            <artifactId>jazzer-junit</artifactId>
            <scope>test</scope>
        </dependency>
    </dependencies>

    <build>
        <directory>${project.basedir}/${rr.target}</directory>
        <pluginManagement>
            <plugins>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-compiler-plugin</artifactId>
                    <version>3.14.0</version>
                    <configuration>
                        <compilerArgs>
                            <arg>-Xlint:all,-processing,-serial</arg>
                        </compilerArgs>
                    </configuration>
                </plugin>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-surefire-plugin</artifactId>
                    <version>3.5.4</version>
                    <configuration>
                        <systemPropertyVariables>
                            <robustroute.root>${rr.root}</robustroute.root>
                            <!-- replaying the fuzz corpus needs no Jazzer agent (its hooks instrument every class
                                 loaded, minutes per module on a loaded machine); the fuzz profile turns it on -->
                            <jazzer.hooks>false</jazzer.hooks>
                        </systemPropertyVariables>
                        <!-- AssertJ Swing's timer monitor reads java.util.TimerTask's fields by reflection: without
                             the opened package every GUI test logs an InaccessibleObjectException warning -->
                        <argLine>-Xmx2g --add-opens java.base/java.util=ALL-UNNAMED</argLine>
                    </configuration>
                </plugin>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-jar-plugin</artifactId>
                    <version>3.4.2</version>
                </plugin>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-resources-plugin</artifactId>
                    <version>3.3.1</version>
                </plugin>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-install-plugin</artifactId>
                    <version>3.1.4</version>
                </plugin>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-clean-plugin</artifactId>
                    <version>3.4.1</version>
                </plugin>
                <plugin>
                    <groupId>org.apache.maven.plugins</groupId>
                    <artifactId>maven-shade-plugin</artifactId>
                    <version>3.6.0</version>
                </plugin>
                <plugin>
                    <groupId>org.codehaus.mojo</groupId>
                    <artifactId>exec-maven-plugin</artifactId>
                    <version>3.6.1</version>
                </plugin>
            </plugins>
        </pluginManagement>
    </build>

    <profiles>
        <!-- Benchmarks against GraphHopper (bench-graphhopper/README.md): only with -Pgraphhopper, so that the
             default build never downloads or builds GraphHopper, which is no dependency of the product. -->
        <profile>
            <id>graphhopper</id>
            <modules>
                <module>bench-graphhopper</module>
            </modules>
        </profile>
        <!-- Coverage-guided fuzzing with Jazzer for fuzz.duration, one fuzz test class per run:
             mvn -B -o test -Pfuzz -pl core-graph -Dfuzz.test=OsmXmlFuzzTest -Dfuzz.duration=10m
             (-pl terrain-raster -am for a reader of another module; -Drr.target=target-fuzz keeps the classes apart
             from those of ordinary builds, so that building on while the fuzzer runs does not swap them under it).
             New findings are written beside the seed corpus as crash-* files; the corpus Jazzer grows lands in
             .cifuzz-corpus/ of the module (not in git). The heap is kept small so that an input that makes a
             reader allocate without bound is reported as a finding instead of passing slowly. -->
        <profile>
            <id>fuzz</id>
            <build>
                <pluginManagement>
                    <plugins>
                        <plugin>
                            <groupId>org.apache.maven.plugins</groupId>
                            <artifactId>maven-surefire-plugin</artifactId>
                            <configuration>
                                <test>${fuzz.test}</test>
                                <failIfNoSpecifiedTests>false</failIfNoSpecifiedTests>
                                <argLine>-Xmx1g -XX:-OmitStackTraceInFastThrow</argLine>
                                <environmentVariables>
                                    <JAZZER_FUZZ>1</JAZZER_FUZZ>
                                </environmentVariables>
                                <systemPropertyVariables>
                                    <jazzer.hooks>true</jazzer.hooks>
                                    <jazzer.max_duration>${fuzz.duration}</jazzer.max_duration>
                                    <!-- @Timeout on a fuzz test is the time limit per input, which Jazzer hands to
                                         libFuzzer; JUnit must not apply it to the whole fuzzing run -->
                                    <junit.jupiter.execution.timeout.mode>disabled</junit.jupiter.execution.timeout.mode>
                                </systemPropertyVariables>
                            </configuration>
                        </plugin>
                    </plugins>
                </pluginManagement>
            </build>
        </profile>
    </profiles>
</project>
