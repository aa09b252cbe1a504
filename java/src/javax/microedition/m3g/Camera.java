package javax.microedition.m3g;

/**
 * A Node holding a projection: GENERIC (any matrix), PARALLEL or
 * PERSPECTIVE. New cameras are GENERIC with the identity matrix.
 */
public class Camera extends Node {

    public static final int GENERIC = 48;
    public static final int PARALLEL = 49;
    public static final int PERSPECTIVE = 50;

    public Camera() {
        super(Native.cameraCreate(), true);
    }

    Camera(long handle, boolean created) {
        super(handle, created);
    }

    public int getProjection(Transform transform) {
        return Native.cameraGetProjectionMatrix(this, Transform.matrixOf(transform));
    }

    public int getProjection(float[] params) {
        return Native.cameraGetProjectionParams(this, params);
    }

    public void setGeneric(Transform transform) {
        Native.cameraSetGeneric(this, Transform.matrixOf(transform));
    }

    public void setParallel(float fovy, float aspectRatio, float near, float far) {
        Native.cameraSetParallel(this, fovy, aspectRatio, near, far);
    }

    public void setPerspective(float fovy, float aspectRatio, float near, float far) {
        Native.cameraSetPerspective(this, fovy, aspectRatio, near, far);
    }
}
