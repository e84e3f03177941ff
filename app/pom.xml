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
    <artifactId>app</artifactId>
    <name>RobustRoute app</name>

    <dependencies>
        <dependency><groupId>org.robustroute</groupId><artifactId>core-graph</artifactId></dependency>
        <dependency><groupId>org.robustroute</groupId><artifactId>core-graph</artifactId><type>test-jar</type><scope>test</scope></dependency>
        <dependency><groupId>org.robustroute</groupId><artifactId>terrain-raster</artifactId></dependency>
        <dependency><groupId>org.robustroute</groupId><artifactId>robustness</artifactId></dependency>
        <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
        <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-core</artifactId></dependency>
        <dependency><groupId>org.jfree</groupId><artifactId>jfreechart</artifactId></dependency>
        <dependency><groupId>com.formdev</groupId><artifactId>flatlaf</artifactId></dependency>
        <dependency><groupId>org.assertj</groupId><artifactId>assertj-swing</artifactId><scope>test</scope></dependency>
    </dependencies>

    <build>
        <plugins>
            <plugin>
                <groupId>org.apache.maven.plugins</groupId>
                <artifactId>maven-shade-plugin</artifactId>
                <executions>
                    <execution>
                        <phase>package</phase>
                        <goals><goal>shade</goal></goals>
                        <configuration>
                            <finalName>robustroute</finalName>
                            <createDependencyReducedPom>false</createDependencyReducedPom>
                            <transformers>
                                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                                    <mainClass>org.robustroute.app.Main</mainClass>
                                    <manifestEntries><Multi-Release>true</Multi-Release></manifestEntries>
                                </transformer>
                            </transformers>
                            <filters>
                                <filter>
                                    <artifact>*:*</artifact>
                                    <excludes>
                                        <exclude>module-info.class</exclude>
                                        <exclude>META-INF/versions/*/module-info.class</exclude>
                                        <exclude>META-INF/*.SF</exclude>
                                        <exclude>META-INF/*.DSA</exclude>
                                        <exclude>META-INF/*.RSA</exclude>
                                    </excludes>
                                </filter>
                            </filters>
                        </configuration>
                    </execution>
                </executions>
            </plugin>
        </plugins>
    </build>
</project>
