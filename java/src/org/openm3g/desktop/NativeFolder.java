package org.openm3g.desktop;

import java.io.File;
import java.io.IOException;
import java.io.RandomAccessFile;
import java.util.Locale;

/**
 * The folder of m3g.jar that holds the JNI library for the running JVM:
 * {@code /native/<folder>/libm3gjni.so}, with folder one of linux-x86_64,
 * linux-x86, linux-aarch64, linux-armhf, linux-armel (and macos-/windows-
 * plus the same architecture names on those systems).
 *
 * <p>On 32-bit ARM, os.arch ("arm") does not say which float ABI the
 * process uses, and a library of the other ABI either fails to load or, with
 * a lax loader, passes floats in the wrong registers. The ABI is read from
 * the ELF header of the running executable ({@code /proc/self/exe}): every
 * object in a process shares one float ABI (glibc's loader refuses a library
 * of the other one), and EABI 5 linkers record it in {@code e_flags}
 * (EF_ARM_ABI_FLOAT_HARD 0x400, EF_ARM_ABI_FLOAT_SOFT 0x200). Executables
 * without either flag are told apart by their program interpreter
 * ({@code ld-linux-armhf.so.3} against {@code ld-linux.so.3}). When
 * {@code /proc/self/exe} cannot be read, the JVM's {@code sun.arch.abi}
 * property decides if it is set (only some ARM builds of the JDK set it,
 * e.g. "gnueabihf"). The processor's own features ({@code /proc/self/auxv}
 * HWCAP_VFP) are no guide: an armel process often runs on a VFP-capable
 * CPU.
 */
public final class NativeFolder {

    /** The 32-bit ARM hard-float ABI (floats passed in VFP registers), as in linux-armhf. */
    public static final String ARMHF = "armhf";
    /** The 32-bit ARM soft-float ABI (floats passed in core registers), as in linux-armel. */
    public static final String ARMEL = "armel";

    private static final int EM_ARM = 40;
    private static final int EF_ARM_EABIMASK = 0xff000000;
    private static final int EF_ARM_ABI_FLOAT_SOFT = 0x200;
    private static final int EF_ARM_ABI_FLOAT_HARD = 0x400;
    private static final int PT_INTERP = 3;

    private NativeFolder() {
    }

    /**
     * The folder for this JVM, from its os.name and os.arch and, on 32-bit
     * ARM, the float ABI of the process.
     *
     * @return the folder name, e.g. "linux-armhf"
     * @throws UnsatisfiedLinkError when there is no folder for this platform
     *         (the message says why)
     */
    public static String current() {
        String arch = System.getProperty("os.arch", "");
        String abi = null;
        if (isArm32(arch)) {
            abi = processArmAbi();
        }
        return folder(System.getProperty("os.name", ""), arch, abi);
    }

    /**
     * The folder for a platform; a pure function of its arguments.
     *
     * @param osName the os.name property, e.g. "Linux"
     * @param osArch the os.arch property, e.g. "amd64", "aarch64", "arm"
     * @param armAbi on 32-bit ARM, {@link #ARMHF} or {@link #ARMEL}; ignored
     *        for the other architectures; null when unknown
     * @return the folder name, e.g. "linux-x86_64"
     * @throws UnsatisfiedLinkError for an architecture with no folder, or
     *         32-bit ARM with no known float ABI
     */
    public static String folder(String osName, String osArch, String armAbi) {
        String os = osName == null ? "" : osName.toLowerCase(Locale.ROOT);
        if (os.startsWith("windows")) {
            os = "windows";
        } else if (os.startsWith("mac") || os.startsWith("darwin")) {
            os = "macos";
        } else if (os.equals("linux")) {
            os = "linux";
        } else {
            throw new UnsatisfiedLinkError("no native folder for os.name \"" + osName
                                           + "\" (known: Linux, Mac OS X, Windows)");
        }
        String a = osArch == null ? "" : osArch.toLowerCase(Locale.ROOT);
        String arch;
        if (a.equals("amd64") || a.equals("x86_64") || a.equals("x64")) {
            arch = "x86_64";
        } else if (a.equals("aarch64") || a.equals("arm64")) {
            arch = "aarch64";
        } else if (a.matches("i[3-6]86|x86")) {
            arch = "x86";
        } else if (isArm32(a)) {
            if (!ARMHF.equals(armAbi) && !ARMEL.equals(armAbi)) {
                throw new UnsatisfiedLinkError(
                    "32-bit ARM (os.arch \"" + osArch + "\"): cannot tell whether this JVM uses "
                    + "the hard-float (linux-armhf) or the soft-float (linux-armel) ABI: neither "
                    + "/proc/self/exe nor sun.arch.abi says; give the library with "
                    + "-Dorg.openm3g.library=/path/to/libm3gjni.so");
            }
            arch = armAbi;
        } else {
            throw new UnsatisfiedLinkError("no native folder for os.arch \"" + osArch
                                           + "\" (known: amd64/x86_64, x86, aarch64, arm)");
        }
        return os + "-" + arch;
    }

    /* "arm", "armv7l", "armhf", "armel", ... but not "arm64"/"aarch64". */
    private static boolean isArm32(String arch) {
        String a = arch.toLowerCase(Locale.ROOT);
        return a.startsWith("arm") && !a.equals("arm64");
    }

    /* The float ABI of this process: its executable's ELF header, else sun.arch.abi. */
    private static String processArmAbi() {
        File exe = new File("/proc/self/exe");
        try {
            RandomAccessFile f = new RandomAccessFile(exe, "r");
            try {
                String abi = armAbiOf(f);
                if (abi != null) {
                    return abi;
                }
            } finally {
                f.close();
            }
        } catch (IOException e) {
            // not Linux, or /proc not mounted: fall through
        } catch (SecurityException e) {
            // fall through
        }
        return armAbiOfProperty(System.getProperty("sun.arch.abi"));
    }

    /**
     * The float ABI a sun.arch.abi value names: "gnueabihf" and the JDK's
     * "*-hflt" profiles are armhf, "gnueabi" and "*-sflt" armel.
     *
     * @param abi the property's value, may be null
     * @return {@link #ARMHF}, {@link #ARMEL} or null
     */
    public static String armAbiOfProperty(String abi) {
        if (abi == null) {
            return null;
        }
        String a = abi.toLowerCase(Locale.ROOT);
        if (a.endsWith("eabihf") || a.endsWith("hflt")) {
            return ARMHF;
        }
        if (a.endsWith("eabi") || a.endsWith("sflt")) {
            return ARMEL;
        }
        return null;
    }

    /**
     * The float ABI an ARM ELF file (executable or library) was built for.
     *
     * @param f the file, read from its start
     * @return {@link #ARMHF}, {@link #ARMEL}, or null when the file is not a
     *         32-bit ARM ELF file or records no float ABI
     * @throws IOException when the file cannot be read
     */
    public static String armAbiOf(RandomAccessFile f) throws IOException {
        byte[] h = new byte[52]; // the ELF32 header
        f.seek(0);
        if (f.read(h) != h.length || h[0] != 0x7f || h[1] != 'E' || h[2] != 'L' || h[3] != 'F'
            || h[4] != 1 /* ELFCLASS32 */) {
            return null;
        }
        boolean le = h[5] == 1; // EI_DATA: 1 little-endian, 2 big-endian
        if (u16(h, 18, le) != EM_ARM) {
            return null;
        }
        int flags = (int) u32(h, 36, le);
        if ((flags & EF_ARM_EABIMASK) >>> 24 >= 5) {
            if ((flags & EF_ARM_ABI_FLOAT_HARD) != 0) {
                return ARMHF;
            }
            if ((flags & EF_ARM_ABI_FLOAT_SOFT) != 0) {
                return ARMEL;
            }
        }
        return armAbiOfInterpreter(interpreter(f, h, le));
    }

    /* ld-linux-armhf.so.3 / ld-musl-armhf.so.1 against ld-linux.so.3 / ld-musl-arm.so.1. */
    private static String armAbiOfInterpreter(String interp) {
        if (interp == null) {
            return null;
        }
        String name = interp.substring(interp.lastIndexOf('/') + 1);
        if (name.startsWith("ld-linux-armhf.") || name.startsWith("ld-musl-armhf.")) {
            return ARMHF;
        }
        if (name.startsWith("ld-linux.so.") || name.startsWith("ld-musl-arm.")) {
            return ARMEL;
        }
        return null;
    }

    /* The PT_INTERP path of an ELF32 file, or null. */
    private static String interpreter(RandomAccessFile f, byte[] h, boolean le) throws IOException {
        long phoff = u32(h, 28, le);
        int phentsize = u16(h, 42, le);
        int phnum = u16(h, 44, le);
        if (phentsize < 32 || phnum > 4096) {
            return null;
        }
        byte[] ph = new byte[32];
        for (int i = 0; i < phnum; i++) {
            f.seek(phoff + (long) i * phentsize);
            if (f.read(ph) != ph.length) {
                return null;
            }
            if (u32(ph, 0, le) == PT_INTERP) {
                long size = u32(ph, 16, le);
                if (size == 0 || size > 4096) {
                    return null;
                }
                byte[] s = new byte[(int) size];
                f.seek(u32(ph, 4, le));
                if (f.read(s) != s.length) {
                    return null;
                }
                int n = s.length;
                while (n > 0 && s[n - 1] == 0) {
                    n--;
                }
                return new String(s, 0, n, "ISO-8859-1");
            }
        }
        return null;
    }

    private static int u16(byte[] b, int off, boolean le) {
        int b0 = b[off] & 0xff;
        int b1 = b[off + 1] & 0xff;
        return le ? b0 | b1 << 8 : b0 << 8 | b1;
    }

    private static long u32(byte[] b, int off, boolean le) {
        long v = 0;
        for (int i = 0; i < 4; i++) {
            int shift = le ? 8 * i : 8 * (3 - i);
            v |= (long) (b[off + i] & 0xff) << shift;
        }
        return v;
    }
}
