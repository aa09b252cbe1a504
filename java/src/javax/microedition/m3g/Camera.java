package javax.microedition.m3g;

/**
 * A Node holding a projection: GENERIC (any matrix), PARALLEL or
 * PERSPECTIVE. New cameras are GENERIC with the identity matrix.
 */
public class Camera extends Node {

    /** Projection type: a matrix given with {@link #setGeneric}. */
    public static final int GENERIC = 48;
    /** Projection type: orthographic, set with {@link #setParallel}. */
    public static final int PARALLEL = 49;
    /** Projection type: perspective, set with {@link #setPerspective}. */
    public static final int PERSPECTIVE = 50;

    /** Creates a camera with a {@link #GENERIC} identity projection. */
    public Camera() {
        super(Native.cameraCreate(), true);
    }

    Camera(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Reads the projection's type and its matrix.
     *
     * @param transform receives the projection matrix, or null
     * @return {@link #GENERIC}, {@link #PARALLEL} or {@link #PERSPECTIVE}
     * @throws ArithmeticException if the parameters give no matrix (near equals far)
     */
    public int getProjection(Transform transform) {
        return Native.cameraGetProjectionMatrix(this, Transform.matrixOf(transform));
    }

    /**
     * Reads the projection's type and, for the parallel and perspective types, its four
     * parameters (field of view or height, aspect ratio, near, far).
     *
     * @param params receives the 4 parameters, or null; left unchanged for GENERIC
     * @return {@link #GENERIC}, {@link #PARALLEL} or {@link #PERSPECTIVE}
     * @throws IllegalArgumentException if {@code params} is not null and shorter than 4
     */
    public int getProjection(float[] params) {
        return Native.cameraGetProjectionParams(this, params);
    }

    /**
     * Sets a projection given by a matrix (copied).
     *
     * @param transform the projection matrix
     * @throws NullPointerException if {@code transform} is null
     */
    public void setGeneric(Transform transform) {
        Native.cameraSetGeneric(this, Transform.matrixOf(transform));
    }

    /**
     * Sets an orthographic projection.
     *
     * @param fovy the height of the view volume, in camera units
     * @param aspectRatio width divided by height
     * @param near the near plane's distance (may be negative or above far)
     * @param far the far plane's distance
     * @throws IllegalArgumentException if {@code fovy} or {@code aspectRatio} is not above 0
     */
    public void setParallel(float fovy, float aspectRatio, float near, float far) {
        Native.cameraSetParallel(this, fovy, aspectRatio, near, far);
    }

    /**
     * Sets a perspective projection.
     *
     * @param fovy the vertical field of view in degrees, in (0, 180)
     * @param aspectRatio width divided by height, above 0
     * @param near the near plane's distance, above 0
     * @param far the far plane's distance, above 0
     * @throws IllegalArgumentException if a value is out of its range or NaN
     */
    public void setPerspective(float fovy, float aspectRatio, float near, float far) {
        Native.cameraSetPerspective(this, fovy, aspectRatio, near, far);
    }
}
