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
    <artifactId>terrain-raster</artifactId>
    <name>RobustRoute terrain-raster</name>

    <dependencies>
        <dependency><groupId>org.robustroute</groupId><artifactId>core-graph</artifactId></dependency>
        <dependency><groupId>org.robustroute</groupId><artifactId>core-graph</artifactId><version>${project.version}</version><type>test-jar</type><scope>test</scope></dependency>
        <dependency><groupId>org.apache.sis.storage</groupId><artifactId>sis-geotiff</artifactId></dependency>
        <dependency><groupId>org.apache.sis.non-free</groupId><artifactId>sis-embedded-data</artifactId><scope>runtime</scope></dependency>
        <dependency><groupId>org.apache.derby</groupId><artifactId>derby</artifactId><scope>runtime</scope></dependency>
    </dependencies>

    <build>
        <plugins>
            <plugin>
                <groupId>org.apache.maven.plugins</groupId>
                <artifactId>maven-surefire-plugin</artifactId>
                <configuration>
                    <systemPropertyVariables>
                        <!-- the embedded EPSG database (Derby) writes its log here, not into the source tree -->
                        <derby.stream.error.file>${project.build.directory}/derby.log</derby.stream.error.file>
                    </systemPropertyVariables>
                </configuration>
            </plugin>
        </plugins>
    </build>

</project>
