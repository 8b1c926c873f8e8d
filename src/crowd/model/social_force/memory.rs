//! What a social-force agent carries from one step to the next, held by the
//! model and indexed by agent id (not part of the kinematic state the step
//! loop owns).

/// The social-force model's memory of every agent.
#[derive(Debug, Clone, Default)]
pub struct SocialForceMemory {
    /// The density each agent perceived in its last step [ped/m²]; `None`
    /// before its first step.
    density_ped_m2: Vec<Option<f64>>,
    /// The pace each agent pressed the walker ahead with in its last step
    /// [m/s] (0 when it was not stuck), as its neighbours see it.
    wish_m_s: Vec<f32>,
}

impl SocialForceMemory {
    /// Forgets everything and makes room for `agents` agents, none seen yet.
    pub fn start(&mut self, agents: usize) {
        self.density_ped_m2.clear();
        self.density_ped_m2.resize(agents, None);
        self.wish_m_s.clear();
        self.wish_m_s.resize(agents, 0.0);
    }

    /// The density agent `id` perceived in its last step, if it had one [ped/m²].
    #[inline]
    pub fn density_ped_m2(&self, id: u32) -> Option<f64> {
        self.density_ped_m2[id as usize]
    }

    /// The pace agent `id` pressed the walker ahead with in its last step [m/s].
    #[inline]
    pub fn wish_m_s(&self, id: u32) -> f32 {
        self.wish_m_s[id as usize]
    }

    /// Remembers what agent `id` perceived (`density_ped_m2`) and pressed
    /// with (`wish_m_s`) in this step.
    #[inline]
    pub fn remember(&mut self, id: u32, density_ped_m2: f64, wish_m_s: f64) {
        self.density_ped_m2[id as usize] = Some(density_ped_m2);
        self.wish_m_s[id as usize] = wish_m_s as f32;
    }
}
