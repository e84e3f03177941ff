<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
    <modelVersion>4.0.0</modelVersion>
    <parent>
        <groupId>org.robustroute</groupId>
        <artifactId>robustroute-parent</artifactId>
        <version>0.1.0-SNAPSHOT</version>
    </parent>
    <!-- Benchmarks against GraphHopper, a peer router. Not part of the product: the root pom lists this module
         only in the graphhopper profile (-Pgraphhopper), so the default build, ./run-tests and CI never fetch
         GraphHopper. See README.md here. -->
    <artifactId>bench-graphhopper</artifactId>
    <name>RobustRoute benchmarks against GraphHopper</name>

    <properties>
        <graphhopper.version>11.0</graphhopper.version>
    </properties>

    <dependencies>
        <dependency><groupId>org.robustroute</groupId><artifactId>core-graph</artifactId></dependency>
        <dependency>
            <groupId>com.graphhopper</groupId>
            <artifactId>graphhopper-core</artifactId>
            <version>${graphhopper.version}</version>
        </dependency>
    </dependencies>

    <build>
        <plugins>
            <!-- writes the runtime classpath to target/classpath.txt for the java command of README.md -->
            <plugin>
                <groupId>org.apache.maven.plugins</groupId>
                <artifactId>maven-dependency-plugin</artifactId>
                <version>3.8.1</version>
                <executions>
                    <execution>
                        <id>classpath</id>
                        <phase>package</phase>
                        <goals><goal>build-classpath</goal></goals>
                        <configuration>
                            <includeScope>runtime</includeScope>
                            <outputFile>${project.build.directory}/classpath.txt</outputFile>
                        </configuration>
                    </execution>
                </executions>
            </plugin>
        </plugins>
    </build>
</project>
