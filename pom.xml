<?xml version="1.0" encoding="UTF-8"?>
<!--
  The Maven build of the Java API: m3g-<version>.jar (the classes plus the
  native/<folder>/libm3gjni.so tree that the CMake build stages), a sources
  jar and a javadoc jar, for `mvn install` / deploy.

  The native library is not built here: build the project with CMake first
  (./scripts/build.sh), then
      mvn -B install                       # takes build/java/native-stage
      mvn -B install -Dm3g.build.dir=DIR   # another CMake build folder
  A jar with the cross-built libraries too: scripts/jar-all.sh, then the same.
  The version is include/m3g/m3g_version.h's M3G_LIB_VERSION_*; the
  java_pom_version test keeps the two in step.
-->
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.openm3g</groupId>
  <artifactId>m3g</artifactId>
  <version>0.1.0</version>
  <packaging>jar</packaging>

  <name>openm3g</name>
  <description>JSR 184 (Mobile 3D Graphics API 1.1): javax.microedition.m3g over a native C core, with the JNI library packed for Linux x86-64, aarch64, armhf and armel</description>
  <licenses>
    <license>
      <name>Apache License, Version 2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0.txt</url>
    </license>
  </licenses>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- The CMake build folder whose java/native-stage holds native/<folder>/libm3gjni.so. -->
    <m3g.build.dir>${project.basedir}/build</m3g.build.dir>
    <!-- Where Maven writes (target/ by default; the ctest puts it in its build folder). -->
    <m3g.maven.out>${project.basedir}/target</m3g.maven.out>
    <m3g.native.stage>${m3g.build.dir}/java/native-stage</m3g.native.stage>
  </properties>

  <build>
    <directory>${m3g.maven.out}</directory>
    <sourceDirectory>java/src</sourceDirectory>
    <resources>
      <resource>
        <directory>${m3g.native.stage}</directory>
        <includes>
          <include>native/**</include>
        </includes>
      </resource>
    </resources>

    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <version>3.4.1</version>
        <executions>
          <execution>
            <id>native-library-staged</id>
            <goals>
              <goal>enforce</goal>
            </goals>
            <configuration>
              <rules>
                <requireFilesExist>
                  <files>
                    <file>${m3g.native.stage}/native</file>
                  </files>
                  <message>No native library staged in ${m3g.native.stage}: build the project with CMake first (./scripts/build.sh), or name its build folder with -Dm3g.build.dir=DIR</message>
                </requireFilesExist>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.11.0</version>
        <configuration>
          <!-- As java/CMakeLists.txt: Java 8 class files; raw types kept for old tools. -->
          <release>8</release>
          <compilerArgs>
            <arg>-Xlint:all</arg>
            <arg>-Xlint:-rawtypes</arg>
            <arg>-Xlint:-unchecked</arg>
            <arg>-Xlint:-options</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <!-- The tests are the CMake build's (ctest, JUnit under -Xcheck:jni). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.2.2</version>
        <configuration>
          <skip>true</skip>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.3.0</version>
        <configuration>
          <archive>
            <!-- The same entries as java/MANIFEST.MF.in (the CMake-built m3g.jar). -->
            <manifestEntries>
              <Implementation-Title>openm3g</Implementation-Title>
              <Implementation-Version>${project.version}</Implementation-Version>
              <Implementation-Vendor>openm3g</Implementation-Vendor>
              <Specification-Title>Mobile 3D Graphics API (JSR 184)</Specification-Title>
              <Specification-Version>1.1</Specification-Version>
            </manifestEntries>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <version>3.3.0</version>
        <executions>
          <execution>
            <id>attach-sources</id>
            <goals>
              <goal>jar-no-fork</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <version>3.6.3</version>
        <configuration>
          <quiet>true</quiet>
          <source>8</source>
          <!-- Fails on bad doc comments; completeness of the public package is
               the java_javadoc_complete test's (the helper packages are not API). -->
          <doclint>all,-missing</doclint>
          <doctitle>openm3g ${project.version}: javax.microedition.m3g (JSR 184, M3G 1.1)</doctitle>
        </configuration>
        <executions>
          <execution>
            <id>attach-javadocs</id>
            <goals>
              <goal>jar</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-install-plugin</artifactId>
        <version>3.1.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-clean-plugin</artifactId>
        <version>3.3.2</version>
      </plugin>
    </plugins>
  </build>
</project>
