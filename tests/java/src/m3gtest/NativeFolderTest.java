package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;
import static org.junit.Assume.assumeTrue;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.RandomAccessFile;
import java.net.URL;
import org.openm3g.desktop.NativeFolder;
import org.openm3g.desktop.NativeLoader;
import org.junit.Test;

/**
 * Which folder of m3g.jar the loader takes (org.openm3g.desktop.NativeFolder):
 * the mapping from (os.name, os.arch, float ABI), the ARM float ABI read from
 * ELF headers (real files of Debian's cross sysroots, and headers built here
 * field by field from the ELF and ARM EABI specifications), and that the jar
 * on the class path carries the library in this JVM's folder.
 */
public class NativeFolderTest {

    // ---- the mapping --------------------------------------------------------------------

    @Test
    public void knownPlatforms() {
        assertEquals("linux-x86_64", NativeFolder.folder("Linux", "amd64", null));
        assertEquals("linux-x86_64", NativeFolder.folder("Linux", "x86_64", null));
        assertEquals("linux-aarch64", NativeFolder.folder("Linux", "aarch64", null));
        assertEquals("linux-x86", NativeFolder.folder("Linux", "i386", null));
        assertEquals("linux-armhf", NativeFolder.folder("Linux", "arm", "armhf"));
        assertEquals("linux-armel", NativeFolder.folder("Linux", "arm", "armel"));
        // Some JDKs report the CPU (armv7l) or Debian's name as os.arch.
        assertEquals("linux-armhf", NativeFolder.folder("Linux", "armv7l", "armhf"));
        assertEquals("linux-armel", NativeFolder.folder("Linux", "armv5tel", "armel"));
        assertEquals("macos-aarch64", NativeFolder.folder("Mac OS X", "aarch64", null));
        assertEquals("windows-x86_64", NativeFolder.folder("Windows 10", "amd64", null));
    }

    @Test
    public void theAbiMattersOnlyOn32BitArm() {
        assertEquals("linux-x86_64", NativeFolder.folder("Linux", "amd64", "armel"));
        assertEquals("linux-aarch64", NativeFolder.folder("Linux", "aarch64", "armhf"));
        assertEquals("linux-aarch64", NativeFolder.folder("Linux", "arm64", null));
    }

    @Test
    public void armWithoutAKnownAbiIsAClearError() {
        expectLinkError(null, "arm", null, "linux-armhf", "linux-armel", "-Dorg.openm3g.library");
        expectLinkError(null, "arm", "softfp", "linux-armhf", "linux-armel");
    }

    @Test
    public void unknownArchesAndSystemsAreClearErrors() {
        expectLinkError("Linux", "riscv64", null, "os.arch \"riscv64\"");
        expectLinkError("Linux", "ppc64le", "armhf", "os.arch \"ppc64le\"");
        expectLinkError("Linux", "", null, "os.arch \"\"");
        expectLinkError("SunOS", "amd64", null, "os.name \"SunOS\"");
    }

    private static void expectLinkError(String os, String arch, String abi, String... words) {
        try {
            String f = NativeFolder.folder(os == null ? "Linux" : os, arch, abi);
            fail("expected UnsatisfiedLinkError, got folder " + f);
        } catch (UnsatisfiedLinkError e) {
            for (String w : words) {
                assertTrue("message names " + w + ": " + e.getMessage(),
                           e.getMessage().contains(w));
            }
        }
    }

    @Test
    public void sunArchAbiValues() {
        // Oracle's embedded JDKs: the GNU triple's ABI; OpenJDK's --with-abi-profile names.
        assertEquals("armhf", NativeFolder.armAbiOfProperty("gnueabihf"));
        assertEquals("armel", NativeFolder.armAbiOfProperty("gnueabi"));
        assertEquals("armhf", NativeFolder.armAbiOfProperty("arm-vfp-hflt"));
        assertEquals("armhf", NativeFolder.armAbiOfProperty("armv6-vfp-hflt"));
        assertEquals("armel", NativeFolder.armAbiOfProperty("armv5-vfp-sflt"));
        assertEquals("armel", NativeFolder.armAbiOfProperty("arm-sflt"));
        assertNull(NativeFolder.armAbiOfProperty(null));
        assertNull(NativeFolder.armAbiOfProperty("aarch64"));
        assertNull(NativeFolder.armAbiOfProperty(""));
    }

    // ---- the float ABI of real ELF files ------------------------------------------------

    @Test
    public void realArmLibraries() throws IOException {
        // readelf -h: "Flags: 0x5000400, Version5 EABI, hard-float ABI" and 0x5000200 soft-float.
        abiOfRealFile("/usr/arm-linux-gnueabihf/lib/libc.so.6", "armhf");
        abiOfRealFile("/usr/arm-linux-gnueabi/lib/libc.so.6", "armel");
        abiOfRealFile("/usr/arm-linux-gnueabi/lib/libm.so.6", "armel");
        abiOfRealFile("/usr/aarch64-linux-gnu/lib/libc.so.6", null); // ELF64: not 32-bit ARM
    }

    @Test
    public void thisJvmIsNot32BitArm() throws IOException {
        assumeTrue(System.getProperty("os.arch").matches("amd64|x86_64|aarch64"));
        abiOfRealFile("/proc/self/exe", null);
    }

    private static void abiOfRealFile(String path, String expected) throws IOException {
        File f = new File(path);
        assumeTrue(path + " exists (Debian's cross sysroots)", f.isFile());
        RandomAccessFile r = new RandomAccessFile(f, "r");
        try {
            assertEquals(path, expected, NativeFolder.armAbiOf(r));
        } finally {
            r.close();
        }
    }

    // ---- the float ABI of hand-built headers --------------------------------------------

    @Test
    public void eabi5FlagsDecide() throws IOException {
        assertEquals("armhf", abiOf(arm32(0x05000400, null, true)));
        assertEquals("armel", abiOf(arm32(0x05000200, null, true)));
        // The flags win over an interpreter that says otherwise.
        assertEquals("armhf", abiOf(arm32(0x05000400, "/lib/ld-linux.so.3", true)));
        // Big-endian ARM (armeb) reads the same fields.
        assertEquals("armel", abiOf(arm32(0x05000200, null, false)));
    }

    @Test
    public void withoutFlagsTheInterpreterDecides() throws IOException {
        assertEquals("armhf", abiOf(arm32(0x05000000, "/lib/ld-linux-armhf.so.3", true)));
        assertEquals("armel", abiOf(arm32(0x05000000, "/lib/ld-linux.so.3", true)));
        assertEquals("armhf", abiOf(arm32(0x05000000, "/lib/ld-musl-armhf.so.1", true)));
        assertEquals("armel", abiOf(arm32(0x05000000, "/lib/ld-musl-arm.so.1", true)));
        // Before EABI 5, 0x400 meant EF_ARM_VFP_FLOAT, not the call ABI: ignored.
        assertEquals("armel", abiOf(arm32(0x04000400, "/lib/ld-linux.so.3", true)));
        assertNull(abiOf(arm32(0x04000400, null, true)));
        assertNull(abiOf(arm32(0x05000000, "/system/bin/linker", true)));
        assertNull(abiOf(arm32(0x05000000, null, true)));
    }

    @Test
    public void notArmOrNotElf() throws IOException {
        byte[] x86 = arm32(0x05000400, null, true);
        x86[18] = 3; // EM_386
        assertNull(abiOf(x86));
        byte[] short10 = new byte[10];
        System.arraycopy(x86, 0, short10, 0, 10);
        assertNull(abiOf(short10));
        assertNull(abiOf("#!/bin/sh\necho not an ELF file, but long enough for a header\n"
                         .getBytes("US-ASCII")));
        assertNull(abiOf(new byte[0]));
    }

    /*
     * An ELF32 ARM executable header (52 bytes) with e_flags, and, when interp is
     * given, one PT_INTERP program header (32 bytes at offset 52) naming it
     * (NUL-terminated, at offset 84).
     */
    private static byte[] arm32(int flags, String interp, boolean littleEndian) {
        byte[] path = interp == null ? new byte[0] : (interp + "\0").getBytes();
        byte[] b = new byte[84 + path.length];
        b[0] = 0x7f;
        b[1] = 'E';
        b[2] = 'L';
        b[3] = 'F';
        b[4] = 1;                              // ELFCLASS32
        b[5] = (byte) (littleEndian ? 1 : 2);  // EI_DATA
        b[6] = 1;                              // EV_CURRENT
        put(b, 16, 2, 2, littleEndian);        // e_type ET_EXEC
        put(b, 18, 2, 40, littleEndian);       // e_machine EM_ARM
        put(b, 20, 4, 1, littleEndian);        // e_version
        put(b, 28, 4, interp == null ? 0 : 52, littleEndian); // e_phoff
        put(b, 36, 4, flags, littleEndian);    // e_flags
        put(b, 40, 2, 52, littleEndian);       // e_ehsize
        put(b, 42, 2, 32, littleEndian);       // e_phentsize
        put(b, 44, 2, interp == null ? 0 : 1, littleEndian); // e_phnum
        if (interp != null) {
            put(b, 52, 4, 3, littleEndian);              // p_type PT_INTERP
            put(b, 56, 4, 84, littleEndian);             // p_offset
            put(b, 68, 4, path.length, littleEndian);    // p_filesz
            System.arraycopy(path, 0, b, 84, path.length);
        }
        return b;
    }

    private static void put(byte[] b, int off, int n, int v, boolean le) {
        for (int i = 0; i < n; i++) {
            int shift = 8 * (le ? i : n - 1 - i);
            b[off + i] = (byte) (v >>> shift);
        }
    }

    private static String abiOf(byte[] bytes) throws IOException {
        File f = File.createTempFile("elf", ".bin");
        try {
            FileOutputStream out = new FileOutputStream(f);
            try {
                out.write(bytes);
            } finally {
                out.close();
            }
            RandomAccessFile r = new RandomAccessFile(f, "r");
            try {
                return NativeFolder.armAbiOf(r);
            } finally {
                r.close();
            }
        } finally {
            f.delete();
        }
    }

    // ---- the jar -----------------------------------------------------------------------

    @Test
    public void gatheredArmLibrariesAgreeWithTheirFolder() throws IOException {
        // The build picks a library's folder from its ELF header (native_folder.cmake);
        // this JVM-side reader must name the same ABI for what a gathered jar holds
        // (M3G_JAR_EXTRA_JNI / scripts/jar-all.sh; absent in a host-only build).
        String[] abis = {"armhf", "armel"};
        int seen = 0;
        for (String abi : abis) {
            java.io.InputStream in =
                NativeLoader.class.getResourceAsStream("/native/linux-" + abi + "/libm3gjni.so");
            if (in == null) {
                continue;
            }
            seen++;
            java.io.ByteArrayOutputStream b = new java.io.ByteArrayOutputStream();
            byte[] buf = new byte[65536];
            int n;
            while ((n = in.read(buf)) > 0) {
                b.write(buf, 0, n);
            }
            in.close();
            assertEquals("native/linux-" + abi, abi, abiOf(b.toByteArray()));
        }
        assumeTrue("no ARM libraries gathered into this jar", seen > 0);
    }

    @Test
    public void thisJvmFindsItsFolderInTheJar() {
        String arch = System.getProperty("os.arch");
        assumeTrue(System.getProperty("os.name").equals("Linux"));
        if (arch.equals("amd64")) {
            assertEquals("linux-x86_64", NativeLoader.platform());
        } else if (arch.equals("aarch64")) {
            assertEquals("linux-aarch64", NativeLoader.platform());
        }
        String res = "/native/" + NativeLoader.platform() + "/" + System.mapLibraryName("m3gjni");
        URL url = NativeLoader.class.getResource(res);
        assertNotNull(res + " is packed in the jar", url);
        assertTrue(url + " is in m3g.jar", url.toString().matches("jar:file:.*/m3g\\.jar!" + res));
    }
}
