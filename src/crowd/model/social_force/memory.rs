//! What a social-force agent carries from one step to the next, held by the
//! model and indexed by agent id (not part of the kinematic state the step
//! loop owns).

/// What the model remembers of one agent from its last step.
#[derive(Debug, Clone, Copy, Default)]
struct Recall {
    /// The density it perceived [ped/m²]; `None` before its first step.
    density_ped_m2: Option<f64>,
    /// The pace it pressed the walker ahead with [m/s] (0 when it was not
    /// stuck), as its neighbours see it.
    wish_m_s: f32,
}

/// The social-force model's memory of every agent.
#[derive(Debug, Clone, Default)]
pub struct SocialForceMemory {
    agents: Vec<Recall>,
}

impl SocialForceMemory {
    /// Forgets everything and makes room for `agents` agents, none seen yet.
    pub fn start(&mut self, agents: usize) {
        self.agents.clear();
        self.agents.resize(agents, Recall::default());
    }

    /// The density agent `id` perceived in its last step, if it had one [ped/m²].
    #[inline]
    pub fn density_ped_m2(&self, id: u32) -> Option<f64> {
        self.agents[id as usize].density_ped_m2
    }

    /// The pace agent `id` pressed the walker ahead with in its last step [m/s].
    #[inline]
    pub fn wish_m_s(&self, id: u32) -> f32 {
        self.agents[id as usize].wish_m_s
    }

    /// Remembers what agent `id` perceived (`density_ped_m2`) and pressed
    /// with (`wish_m_s`) in this step.
    #[inline]
    pub fn remember(&mut self, id: u32, density_ped_m2: f64, wish_m_s: f64) {
        self.agents[id as usize] = Recall {
            density_ped_m2: Some(density_ped_m2),
            wish_m_s: wish_m_s as f32,
        };
    }
}
