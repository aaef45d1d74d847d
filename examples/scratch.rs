use spotlight::*;
fn main() {
    let s = SpotLight { beam_width: 1e-3, cut_off_angle: 1e-3, attenuation: [1.0, 0.1, 0.01], radius: 1e4, location: [0.0, 0.0, 3.0], ..SpotLight::VRML97 };
    for p in [[-0.061517, -0.145501, -154.969525], [-1.346551, -3.184893, -3454.844230], [0.0,0.0,-154.969525], [0.0, 0.0, -10.0]] {
        let q = point_from_f64(p);
        let f = fast::Light::compile(&s).unwrap();
        let pr = precise::Light::compile(&s).unwrap();
        let r = point_to_f64(q);
        println!("{:?} ref {} att {} spot {} | fast {:?} | precise {:?}", p, reference::light_arriving(&s, r), reference::attenuation(&s, r), reference::spot_factor(&s, r), f.evaluate(q), pr.evaluate(q));
    }
}
