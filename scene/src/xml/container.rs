//! X3D's `containerField` defaults: the field a child element fills when it names none.

/// The field a child element of the node type `name` fills when it names none: `children` for
/// X3D's child nodes (and for the node types not listed here), otherwise the field X3D gives
/// its type (Appearance `appearance`, Box `geometry`, …).
pub(super) fn default_container(name: &str) -> &'static str {
    match name {
        "MetadataBoolean" | "MetadataDouble" | "MetadataFloat" | "MetadataInteger"
        | "MetadataSet" | "MetadataString" => "metadata",
        "Appearance" => "appearance",
        "Material" | "TwoSidedMaterial" | "PhysicalMaterial" | "UnlitMaterial" => "material",
        "Arc2D"
        | "ArcClose2D"
        | "Box"
        | "Circle2D"
        | "Cone"
        | "Cylinder"
        | "Disk2D"
        | "ElevationGrid"
        | "Extrusion"
        | "GeoElevationGrid"
        | "IndexedFaceSet"
        | "IndexedLineSet"
        | "IndexedQuadSet"
        | "IndexedTriangleFanSet"
        | "IndexedTriangleSet"
        | "IndexedTriangleStripSet"
        | "LineSet"
        | "NurbsCurve"
        | "NurbsPatchSurface"
        | "NurbsSweptSurface"
        | "NurbsSwungSurface"
        | "NurbsTrimmedSurface"
        | "PointSet"
        | "Polyline2D"
        | "Polypoint2D"
        | "QuadSet"
        | "Rectangle2D"
        | "Sphere"
        | "Text"
        | "TriangleFanSet"
        | "TriangleSet"
        | "TriangleSet2D"
        | "TriangleStripSet" => "geometry",
        "ImageTexture"
        | "PixelTexture"
        | "MovieTexture"
        | "MultiTexture"
        | "ComposedCubeMapTexture"
        | "GeneratedCubeMapTexture"
        | "ImageCubeMapTexture"
        | "ComposedTexture3D"
        | "ImageTexture3D"
        | "PixelTexture3D" => "texture",
        "TextureTransform"
        | "MultiTextureTransform"
        | "TextureTransform3D"
        | "TextureTransformMatrix3D" => "textureTransform",
        "TextureProperties" => "textureProperties",
        "Coordinate" | "CoordinateDouble" | "GeoCoordinate" => "coord",
        "Normal" => "normal",
        "Color" | "ColorRGBA" => "color",
        "TextureCoordinate"
        | "TextureCoordinate3D"
        | "TextureCoordinate4D"
        | "TextureCoordinateGenerator"
        | "MultiTextureCoordinate" => "texCoord",
        "FogCoordinate" => "fogCoord",
        "FontStyle" | "ScreenFontStyle" => "fontStyle",
        "FillProperties" => "fillProperties",
        "LineProperties" => "lineProperties",
        "AcousticProperties" => "acousticProperties",
        "ComposedShader" | "PackagedShader" | "ProgramShader" => "shaders",
        "ShaderPart" => "parts",
        "ShaderProgram" => "programs",
        "FloatVertexAttribute" | "Matrix3VertexAttribute" | "Matrix4VertexAttribute" => "attrib",
        "AudioClip" => "source",
        "GeoOrigin" => "geoOrigin",
        "Layer" | "LayoutLayer" => "layers",
        "Viewport" => "viewport",
        "Layout" => "layout",
        "Contour2D" => "trimmingContour",
        _ => "children",
    }
}

#[cfg(test)]
mod tests {
    use super::default_container;

    #[test]
    fn children_fill_children_and_shape_parts_their_own_fields() {
        for name in [
            "SpotLight",
            "Transform",
            "Shape",
            "Inline",
            "ProtoInstance",
            "Unknown",
        ] {
            assert_eq!(default_container(name), "children", "{name}");
        }
        assert_eq!(default_container("MetadataFloat"), "metadata");
        assert_eq!(default_container("Appearance"), "appearance");
        assert_eq!(default_container("Box"), "geometry");
    }
}
