// The parts of three.js the report's hypothesis browser uses, bundled by
// tools/node/three-bundle.mjs (esbuild: tree-shaken, minified, one classic
// script defining the global CONIECTURA_THREE) and inlined into report.html.
export {
    AmbientLight,
    BufferAttribute,
    BufferGeometry,
    Color,
    DirectionalLight,
    DoubleSide,
    EdgesGeometry,
    HemisphereLight,
    LineBasicMaterial,
    LineSegments,
    Mesh,
    MeshLambertMaterial,
    PerspectiveCamera,
    Raycaster,
    Scene,
    SRGBColorSpace,
    Vector2,
    Vector3,
    WebGLRenderer,
} from 'three';
export { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
