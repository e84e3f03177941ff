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
    <artifactId>core-graph</artifactId>
    <name>RobustRoute core-graph</name>

    <dependencies>
        <dependency><groupId>org.openstreetmap.osmosis</groupId><artifactId>osmosis-core</artifactId></dependency>
        <dependency><groupId>org.openstreetmap.osmosis</groupId><artifactId>osmosis-xml</artifactId></dependency>
        <dependency><groupId>org.openstreetmap.osmosis</groupId><artifactId>osmosis-pbf</artifactId></dependency>
        <!-- osmosis-pbf's block and message classes, which PbfBlockStream decodes with on several threads -->
        <dependency><groupId>org.openstreetmap.pbf</groupId><artifactId>osmpbf</artifactId></dependency>
        <dependency><groupId>net.sf.geographiclib</groupId><artifactId>GeographicLib-Java</artifactId></dependency>
        <dependency><groupId>com.fasterxml.jackson.dataformat</groupId><artifactId>jackson-dataformat-yaml</artifactId></dependency>
    </dependencies>
    <build>
        <resources>
            <resource>
                <directory>src/main/resources</directory>
            </resource>
            <!-- The defaults in config/ travel inside the jar, so the command works from anywhere. -->
            <resource>
                <directory>${project.basedir}/../config</directory>
                <targetPath>config</targetPath>
            </resource>
        </resources>
        <plugins>
            <!-- Test support shared with the other modules' tests: ReferenceDijkstra, ConfigFixtures. -->
            <plugin>
                <groupId>org.apache.maven.plugins</groupId>
                <artifactId>maven-jar-plugin</artifactId>
                <executions>
                    <execution>
                        <goals><goal>test-jar</goal></goals>
                    </execution>
                </executions>
            </plugin>
        </plugins>
    </build>

</project>
