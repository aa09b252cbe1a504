// Run in source-file mode (java -cp m3g-classes.jar LoaderProbe.java) by
// loader_errors.cmake: prints the message of the loader's UnsatisfiedLinkError,
// or "loaded".
public class LoaderProbe {
    public static void main(String[] args) {
        try {
            org.openm3g.desktop.NativeLoader.load();
            System.out.println("loaded");
        } catch (UnsatisfiedLinkError e) {
            System.out.println(e.getMessage());
        }
    }
}
